-- Soak attack: concat_hog.
require('soak_attack')(function()
  local s = 'x'
  for _ = 1, 100 do s = s .. s end
end)
