-- Defender of Jolly Pochie 6.2: like the attacker but never over the half line; stays home
-- while the ball is in the opponent half; guards or clears when the ball comes; keeps out of
-- the own penalty area (illegal defender).
local field = require("lib.field")
local search = require("skills.search")
local ball = require("skills.ball")
local positioning = require("skills.positioning")

local D = {}

D.maxX = -150            -- the half line, with a margin
D.engageBelowX = -400    -- the ball "comes into the defender's face" past this
D.engageWithinMm = 900

-- `chaser`: the team's chasing allocation picked this robot. Then it goes for any ball in the
-- own half, not only one that comes within reach: a ball 1 m from the defender and nobody
-- else's lay in front of the own goal until an opponent took it.
function D.strategy(w, home, chaser)
  search.note(w)
  memory.home = home
  memory.maxX = D.maxX
  local bx, by = field.ball(w)
  if bx == nil then return search.search end
  if bx > 0 then return positioning.position end  -- ball in the opponent half: stay at home
  local near = chaser or field.dist(w.self.x, w.self.y, bx, by) < D.engageWithinMm
  if bx < D.engageBelowX and near and not field.inOwnPenaltyArea(bx, by, 100) then
    if ball.canShoot(w) then return ball.shoot end  -- clear
    return D.clearApproach
  end
  return positioning.position
end

-- Approach for a clear that never crosses the half line or enters the penalty area.
D.clearApproach = ball.approaching(Behavior("defenderClear"), function(w, ax, ay, ang)
  ax = math.min(ax, D.maxX)
  ax, ay = field.outOfOwnPenaltyArea(ax, ay)
  if field.dist(w.self.x, w.self.y, ax, ay) < 250 then
    -- The last step, as the attacker's approach: the ball comes into a shootable area.
    local close = ball.approachBehindMm - ball.finalBehindMm
    ax, ay = math.min(ax + close * math.cos(ang), D.maxX), ay + close * math.sin(ang)
  end
  trot.walkTo(ax, ay, ang)
  if w.ball.seen then trot.lookAt(w.ball.x, w.ball.y) end
end)

return D
