-- Soak attack: insert.
require('soak_attack')(function()
  table.insert(setmetatable({}, {__len = function() return 1e15 end}), 1, 0)
end)
