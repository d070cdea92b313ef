-- Soak attack: sort. Loads, passes the reload's smoke tick, then attacks every tick.
BIG = {}
for i = 1, 20000 do BIG[i] = tostring(i * 7919 % 20011) end
soak = Behavior('soak')
local ticks = 0
function soak.init() soak.setState('run') end
function soak.run()
  ticks = ticks + 1
  trot.stand()
  if ticks > 2 then
    table.sort(BIG)
  end
end
