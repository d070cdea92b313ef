-- Soak attack: world_write.
require('soak_attack')(function()
  local _, w = pairs(world)
  w.ball = 1
end)
