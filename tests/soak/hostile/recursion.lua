-- Soak attack: recursion. Loads, passes the reload's smoke tick, then attacks every tick.
soak = Behavior('soak')
local ticks = 0
function soak.init() soak.setState('run') end
function soak.run()
  ticks = ticks + 1
  trot.stand()
  if ticks > 2 then
    local function f() return f() + 1 end
    f()
  end
end
