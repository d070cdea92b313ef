-- Field geometry (Four-Legged League 2005-2006, data/fields/fll2006.yaml) and frame helpers.
-- Scripts see the team frame: origin at the centre spot, x towards the goal the team attacks
-- (whichever colour it is), own goal at -x, mm and rad.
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

-- A field player's target moved out of its own penalty area (illegal defender), in front of it.
function F.outOfOwnPenaltyArea(x, y)
  if F.inOwnPenaltyArea(x, y, 50) then return -F.halfLength + F.penaltyDepth + 80, y end
  return x, y
end

-- On the carpet: a ball estimate far outside the field is a tracking artefact, not a ball.
F.plausibleMarginMm = 400
function F.plausible(x, y)
  return math.abs(x) <= F.halfLength + F.plausibleMarginMm and math.abs(y) <= F.halfWidth + F.plausibleMarginMm
end

-- Two teammates who see the ball now and agree on it outvote the robot's own estimate when it
-- lies far from both. Up close, a robot now and then sees a ball that is not there (the cause is
-- not traced yet); in seed 4 one chased such a ball in front of it for seconds, and as the
-- nearest to "its" ball it kept the chaser role while the real ball lay in front of its own goal.
F.outvoteFreshS = 0.5      -- a teammate's ball this fresh counts
F.outvoteAgreeMm = 600     -- two teammates' balls this close agree
F.outvoteApartMm = 1200    -- and outvote an own estimate this far from both
function F.ownBallOutvoted(w)
  local fresh = {}
  for _, m in ipairs(w.teammates) do
    if m.age < F.outvoteFreshS + 0.5 and m.ballAge < F.outvoteFreshS and m.ballConfidence > 0
        and F.dist(m.ballX, m.ballY, w.ball.fieldX, w.ball.fieldY) > F.outvoteApartMm then
      for _, other in ipairs(fresh) do
        if F.dist(m.ballX, m.ballY, other.ballX, other.ballY) < F.outvoteAgreeMm then return true end
      end
      fresh[#fresh + 1] = m
    end
  end
  return false
end

-- The own ball estimate is usable: known, on the carpet and not outvoted by two teammates.
function F.ownBallUsable(w)
  return w.ball.confidence > 0 and F.plausible(w.ball.fieldX, w.ball.fieldY) and not F.ownBallOutvoted(w)
end

-- Where the ball is believed to be, in the field frame: own estimate when fresh, else the
-- team's, else nil. The second result says whose.
function F.ball(w)
  if w.ball.age < 2.0 and F.ownBallUsable(w) then
    return w.ball.fieldX, w.ball.fieldY, "own"
  end
  if w.teamBall.valid and w.teamBall.age < 3.0 and F.plausible(w.teamBall.x, w.teamBall.y) then
    return w.teamBall.x, w.teamBall.y, "team"
  end
  return nil
end

return F
