-- Soak attack: recursion.
require('soak_attack')(function()
  local function f() return f() + 1 end
  f()
end)
