-- Soak attack: loop.
require('soak_attack')(function()
  while true do end
end)
