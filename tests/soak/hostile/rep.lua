-- Soak attack: rep.
require('soak_attack')(function()
  local s = string.rep('', 1e17) .. string.rep('', 1e17, '')
  local t = ('x'):rep(1e17)
end)
