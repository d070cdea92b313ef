-- The team's strategy (behaviors/lua/main.lua) under checks that must hold every cycle.
require("main")
local field = require("lib.field")

function attackerTeam(w) return team(w) end

function defenderTeam(w)
  assert(w.self.x < 0, "the defender crossed the half line: x = " .. w.self.x)
  return team(w)
end

function goalieTeam(w) return team(w) end

function supporterTeam(w)
  local bx, by = field.ball(w)
  if bx then
    assert(field.dist(w.self.x, w.self.y, bx, by) > 500, "without team comm the supporter went to the ball")
  end
  return team(w)
end

function penaltyTeam(w) return penalty(w) end
