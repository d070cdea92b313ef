-- Soak attack: huge_line.
require('soak_attack')(function()
  error('x:99999999999: boom', 0)
end)
