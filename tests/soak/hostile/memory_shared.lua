-- Soak attack: memory_shared. Loads, passes the reload's smoke tick, then attacks every tick.
soak = Behavior('soak')
local ticks = 0
function soak.init() soak.setState('run') end
function soak.run()
  ticks = ticks + 1
  trot.stand()
  if ticks > 2 then
    if not memory[1] then
      local big = {}
      for i = 1, 60000 do big[i] = i end
      for i = 1, 8 do memory[i] = big end
      memory.self = memory
    end
  end
end
