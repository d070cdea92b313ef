-- Soak attack: memory_nil.
require('soak_attack')(function()
  memory = nil
end)
