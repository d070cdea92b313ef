-- Soak attack: memory_hog.
require('soak_attack')(function()
  local t = {}
  for i = 1, 1e8 do t[i] = {i} end
end)
