-- Soak attack: sort.
BIG = {}
for i = 1, 20000 do BIG[i] = tostring(i * 7919 % 20011) end
require('soak_attack')(function()
  table.sort(BIG)
end)
