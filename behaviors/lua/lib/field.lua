-- Field geometry (Four-Legged League 2005-2006, data/fields/fll2006.yaml) and frame helpers.
-- Field frame: origin at the centre spot, x towards the opponent goal, mm and rad.
local F = {
  length = 5400, width = 3600,
  halfLength = 2700, halfWidth = 1800,
  goalWidth = 800,
  penaltyWidth = 1300, penaltyDepth = 650,
  ownGoal = { x = -2700, y = 0 },
  oppGoal = { x = 2700, y = 0 },
}

function F.dist(ax, ay, bx, by) return math.sqrt((ax - bx) ^ 2 + (ay - by) ^ 2) end

function F.wrap(a)
  while a > math.pi do a = a - 2 * math.pi end
  while a < -math.pi do a = a + 2 * math.pi end
  return a
end

-- Field point -> robot frame of the pose (x, y, theta).
function F.toRobot(px, py, x, y, theta)
  local dx, dy = px - x, py - y
  local c, s = math.cos(theta), math.sin(theta)
  return c * dx + s * dy, -s * dx + c * dy
end

function F.clampToField(x, y, margin)
  margin = margin or 150
  local hx, hy = F.halfLength - margin, F.halfWidth - margin
  return math.max(-hx, math.min(hx, x)), math.max(-hy, math.min(hy, y))
end

function F.inOwnPenaltyArea(x, y, margin)
  margin = margin or 0
  return x < -F.halfLength + F.penaltyDepth + margin and math.abs(y) < F.penaltyWidth / 2 + margin
end

-- Where the ball is believed to be, in the field frame: own estimate when fresh, else the
-- team's, else nil. The second result says whose.
function F.ball(w)
  if w.ball.confidence > 0 and w.ball.age < 2.0 then return w.ball.fieldX, w.ball.fieldY, "own" end
  if w.teamBall.valid and w.teamBall.age < 3.0 then return w.teamBall.x, w.teamBall.y, "team" end
  return nil
end

return F
