-- Ball handling: approach (6.1.2, with a potential field for the alignment, UChile1), catch,
-- turn with the ball, the shots (6.1.3, ch. 7) and shootAfterCatch.
local field = require("lib.field")
local potential = require("lib.potential")
local shots = require("lib.shots")
local walking = require("lib.walking")

local K = {}

K.catchRangeMm = 200        -- ball this close in front can be caught (catch reaches 70 mm around x 150)
K.shootRangeMm = 300        -- the far areas end at x 270, |y| 95
K.catchTimeoutS = 2.5       -- regulation time for continuous catching (the rules)

-- Approach point behind the ball on the line from the target goal, reached through a field
-- that attracts to it and repels from the ball (so the robot walks around, not into, it).
K.approachBehindMm = 320     -- the approach point, behind the ball on the line from the goal
K.finalBehindMm = 190        -- the last step puts the ball at x ~ 190: a near or far area
K.grabDistanceMm = 1200      -- a supporter goes for its own fresh ball this close
K.grabDistanceNoCommMm = 600 -- the same without team messages, when nobody knows who chases

function K.approachTarget(bx, by, tx, ty)
  local ang = math.atan(ty - by, tx - bx)
  local behind = K.approachBehindMm
  return bx - behind * math.cos(ang), by - behind * math.sin(ang), ang
end

-- An approach: a walking behaviour (lib.walking) whose `walk(w, ax, ay, ang, bx, by)` goes for
-- the approach pose behind the ball on the field, for the opponent goal; with the ball nowhere
-- on the field it does nothing that tick. `shortcut(w)`, when given, comes first and takes the
-- tick when it returns true.
function K.approaching(b, walk, shortcut)
  return walking.behavior(b, function(w)
    if shortcut ~= nil and shortcut(w) then return end
    local bx, by = field.ball(w)
    if bx == nil then return end
    local ax, ay, ang = K.approachTarget(bx, by, field.oppGoal.x, field.oppGoal.y)
    walk(w, ax, ay, ang, bx, by)
  end)
end

function K.approachField(bx, by, ax, ay)
  return {
    potential.point(ax, ay, "inverse", -4000),          -- UChile: W < 0 attracts
    potential.point(bx, by, "gaussian", -2.0, 160),     -- NUbots: alpha < 0 repels
  }
end

-- The robot's own ball estimate is fresh and plausible: trust it in the robot frame, which does
-- not depend on the self pose (often poor in a match).
function K.ownBallFresh(w)
  return w.ball.age < 1.0 and w.ball.distance < 5000 and field.ownBallUsable(w)
end

local function clamp(v, lo, hi) return math.max(lo, math.min(hi, v)) end

-- Walk at a ball seen in the robot frame: turn to it, go forward while roughly facing it,
-- side-step when close, so it comes into a shootable area (x ~ 190 mm, centred).
function K.walkAtBall(bx, by)
  local bearing = math.atan(by, bx)
  local d = math.sqrt(bx * bx + by * by)
  local vx = math.abs(bearing) < 0.6 and clamp(1.2 * (bx - K.finalBehindMm), -100, 250) or 0
  local vy = d < 500 and clamp(2.0 * by, -150, 150) or 0
  trot.walk(vx, vy, clamp(1.8 * bearing, -1.5, 1.5))
  trot.lookAt(bx, by)
end

-- Walking straight at the ball pushes it on towards the opponent goal while the goal lies
-- within this angle of the ball's bearing; beyond it the robot first goes round behind the ball.
K.directWithinRad = 1.6

local function goalBearingOf(w)
  return field.wrap(math.atan(field.oppGoal.y - w.self.y, field.oppGoal.x - w.self.x) - w.self.theta)
end

-- Straight at the robot's own fresh ball when that pushes it on, or when the pose is poor or the
-- ball close. The straight walk needs no pose for itself, only to tell the side the goal is on.
local function walkStraightAtBall(w)
  if not K.ownBallFresh(w) then return false end
  local behindBall = math.abs(field.wrap(goalBearingOf(w) - w.ball.bearing)) < K.directWithinRad
  if w.self.confidence < 0.5 or w.ball.distance < 700 or behindBall then
    K.walkAtBall(w.ball.x, w.ball.y)
    return true
  end
  return false
end

K.approach = K.approaching(Behavior("approach"), function(w, ax, ay, ang, bx, by)
  if w.self.player ~= 1 then ax, ay = field.outOfOwnPenaltyArea(ax, ay) end  -- the goalie may enter
  local d = field.dist(w.self.x, w.self.y, ax, ay)
  if d > 250 then
    local hx, hy = potential.descend(K.approachField(bx, by, ax, ay), w.self.x, w.self.y, 150, 2)
    trot.walkTo(hx, hy, ang)
  else
    local close = K.approachBehindMm - K.finalBehindMm
    trot.walkTo(ax + close * math.cos(ang), ay + close * math.sin(ang), ang)
  end
  if w.ball.seen then trot.lookAt(w.ball.x, w.ball.y) else trot.headScan(0) end
end, walkStraightAtBall)

-- A shot: choose by area and target bearing, play the motion until it finishes (non-stop).
local function makeShot(name, pick)
  local b = NonstopBehavior(name)
  function b.init()
    memory.shot = pick()
    if memory.shot == nil then b.setState("finish") else b.setState("kick") end
  end
  function b.kick()
    trot.motion(memory.shot)
    trot.team{ intention = 1 }
    b.setState("wait")
  end
  function b.wait()
    trot.motion(memory.shot)
    if (world.motion.finished and b.timeInState() > 0.1) or b.timeInState() > 2.0 then
      trot.team{ intention = 0 }
      b.setState("finish")
    end
  end
  return b
end

local function goalBearing() return goalBearingOf(world) end

K.shoot = makeShot("shoot", function()
  return shots.select(world.ball.x, world.ball.y, goalBearing()) or shots.select(170, 0, goalBearing())
end)
K.strongShot = makeShot("strongShot", function() return shots.strong end)
K.shotAfterCatch = makeShot("shotAfterCatch", function() return shots.afterCatch end)

K.catch = NonstopBehavior("catch")
function K.catch.init() K.catch.setState("grab") end
function K.catch.grab()
  trot.motion(shots.catch)
  if world.motion.finished and K.catch.timeInState() > 0.2 then K.catch.setState("finish") end
  if K.catch.timeInState() > 1.5 then K.catch.setState("finish") end
end

-- With the ball caught: turn to the opponent goal; shoot when facing it or the time is up.
K.turnWithBall = NonstopBehavior("turnWithBall")
function K.turnWithBall.init() K.turnWithBall.setState("turn") end
function K.turnWithBall.turn()
  local e = goalBearing()
  trot.walk(0, 0, e > 0 and 1.0 or -1.0)
  if math.abs(e) < 0.2 or K.turnWithBall.timeInState() > K.catchTimeoutS - 0.5 then
    K.turnWithBall.setState("finish")
  end
end

K.shootAfterCatch = ComboBehavior("shootAfterCatch", K.catch, K.turnWithBall, K.shotAfterCatch)

-- AtMAX approaches more carefully: slower, straighter, closer.
K.carefulApproach = K.approaching(Behavior("carefulApproach"), function(w, ax, ay, ang)
  if field.dist(w.self.x, w.self.y, ax, ay) > 80 then
    trot.walkTo(ax, ay, ang)
  else
    trot.walk(60, w.ball.y * 0.8, 0)
  end
  trot.lookAt(w.ball.x, w.ball.y)
end)

function K.canCatch(w)
  return w.ball.seen and w.ball.x > 120 and w.ball.distance < K.catchRangeMm and math.abs(w.ball.y) < 50
end
-- Close to the chest the camera loses the ball for a frame or two: a ball seen within the last
-- 0.2 s still counts.
function K.canShoot(w)
  return (w.ball.seen or (w.ball.confidence > 0 and w.ball.age < 0.2)) and shots.area(w.ball.x, w.ball.y) ~= nil
    and w.ball.distance < K.shootRangeMm
end

return K
