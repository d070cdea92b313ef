-- Soak attack: huge_message.
require('soak_attack')(function()
  error(string.rep('m', 1e6))
end)
