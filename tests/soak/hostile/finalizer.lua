-- Soak attack: finalizer.
require('soak_attack')(function()
  setmetatable({}, {__gc = function() while true do end end})
end)
