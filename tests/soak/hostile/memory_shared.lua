-- Soak attack: memory_shared.
require('soak_attack')(function()
  if not memory[1] then
    local big = {}
    for i = 1, 60000 do big[i] = i end
    for i = 1, 8 do memory[i] = big end
    memory.self = memory
  end
end)
