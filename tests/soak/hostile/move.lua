-- Soak attack: move.
require('soak_attack')(function()
  table.move({}, 1, 1e17, 2)
end)
