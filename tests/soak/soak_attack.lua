-- The frame of every soak attack: a behaviour that loads, stands through the reload's smoke tick
-- and its first tick after it, then runs `attack` on every tick. soak.py puts this file beside
-- the swapped main.lua, so an attack is `require('soak_attack')(function() ... end)`.
return function(attack)
  soak = Behavior('soak')
  local ticks = 0
  function soak.init() soak.setState('run') end
  function soak.run()
    ticks = ticks + 1
    trot.stand()
    if ticks > 2 then attack() end
  end
end
