-- Soak attack: concat_hog. Loads, passes the reload's smoke tick, then attacks every tick.
soak = Behavior('soak')
local ticks = 0
function soak.init() soak.setState('run') end
function soak.run()
  ticks = ticks + 1
  trot.stand()
  if ticks > 2 then
    local s = 'x'
    for _ = 1, 100 do s = s .. s end
  end
end
