-- Soak attack: require_leak.
require('soak_attack')(function()
  for _ = 1, 200 do pcall(require, 'no.such.module') end
end)
