-- Soak attack: close_loop.
require('soak_attack')(function()
  local x <close> = setmetatable({}, {__close = function() while true do end end})
  error('boom')
end)
