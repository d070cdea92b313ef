-- Soak attack: pattern.
require('soak_attack')(function()
  string.find(string.rep('a', 3000), string.rep('a-', 20) .. 'b')
end)
