-- Soak attack: rep. Loads, passes the reload's smoke tick, then attacks every tick.
soak = Behavior('soak')
local ticks = 0
function soak.init() soak.setState('run') end
function soak.run()
  ticks = ticks + 1
  trot.stand()
  if ticks > 2 then
    local s = string.rep('', 1e17) .. string.rep('', 1e17, '')
    local t = ('x'):rep(1e17)
  end
end
