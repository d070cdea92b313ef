-- Soak attack: pcall_loop.
require('soak_attack')(function()
  for _ = 1, 1e9 do pcall(function() while true do end end) end
end)
