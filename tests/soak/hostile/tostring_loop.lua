-- Soak attack: tostring_loop.
require('soak_attack')(function()
  error(setmetatable({}, {__tostring = function() while true do end end}))
end)
