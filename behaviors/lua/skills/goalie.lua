-- Goalie behaviours of Jolly Pochie 6.3: positioningSearch, guard_position, guard_down,
-- guard_up, guard_combo, approachguard_combo (the clear's approach is the attacker's, skills/ball.lua).
local field = require("lib.field")
local potential = require("lib.potential")

local K = {}

K.homeX = field.ownGoal.x + 250
K.guardHalfWidth = 300

-- UChile1 "Goalie Position": strong attraction to the goal point, repulsive lines at the
-- borders (here the goal posts' segments, so it does not walk into them).
function K.goalField(gx, gy)
  local postY = field.goalWidth / 2
  return {
    potential.point(gx, gy, "inverse", -6000),
    potential.segment(field.ownGoal.x, postY, field.ownGoal.x - 300, postY, "inverse", 800),
    potential.segment(field.ownGoal.x, -postY, field.ownGoal.x - 300, -postY, "inverse", 800),
  }
end

-- Walks in front of the goal without hitting the posts.
K.positioningSearch = Behavior("positioningSearch")
function K.positioningSearch.init() K.positioningSearch.setState("walk") end
function K.positioningSearch.walk()
  local w = world
  local tx, ty = potential.descend(K.goalField(K.homeX, 0), w.self.x, w.self.y, 150, 2)
  trot.walkTo(tx, ty, 0)
  if w.ball.seen then trot.lookAt(w.ball.x, w.ball.y) else trot.headScan(0) end
end

-- Near the right place: shift along the goal line towards the ball's side.
function K.guardSpot(w)
  local bx, by = field.ball(w)
  if bx == nil then return K.homeX, 0 end
  local ang = math.atan(by - field.ownGoal.y, bx - field.ownGoal.x)
  local y = math.max(-K.guardHalfWidth, math.min(K.guardHalfWidth, 250 * math.tan(ang)))
  return K.homeX, y
end

-- Where a seen ball rolling at the goalie crosses its own y axis (robot frame, mm): faster than
-- `minSpeed` towards it (mm per cognition frame, BallModel), within `maxFrames`, and closer than
-- `withinMm` to the robot; else nil.
function K.crossing(w, minSpeed, maxFrames, withinMm)
  if not w.ball.seen or w.ball.vx >= -minSpeed then return nil end
  local t = w.ball.x / -w.ball.vx
  if t <= 0 or t >= maxFrames then return nil end
  local y = w.ball.y + w.ball.vy * t
  if math.abs(y) >= withinMm then return nil end
  return y
end

K.interceptMinSpeed = 4      -- mm per frame (100 mm/s at 25 Hz): slower balls are cleared instead
K.interceptMaxFrames = 50
K.interceptWithinMm = 600    -- crossings wider than this miss the goal anyway

K.guardPosition = Behavior("guard_position")
function K.guardPosition.init() K.guardPosition.setState("walk") end
function K.guardPosition.walk()
  local w = world
  -- A ball on its way: step sideways into its path (the robot faces the ball while guarding);
  -- a goalie that walked to its spot on the goal line watched shots roll past 20 cm beside it.
  local cross = K.crossing(w, K.interceptMinSpeed, K.interceptMaxFrames, K.interceptWithinMm)
  if cross ~= nil then
    trot.walk(0, math.max(-200, math.min(200, 4.0 * cross)), 0)
    trot.lookAt(w.ball.x, w.ball.y)
    return
  end
  local gx, gy = K.guardSpot(w)
  local bx, by = field.ball(w)
  trot.walkTo(gx, gy, bx and math.atan(by - w.self.y, bx - w.self.x) or 0)
  if w.ball.seen then trot.lookAt(w.ball.x, w.ball.y) else trot.headScan(0) end
end

-- Dives to the side the ball will pass, by its position and velocity.
K.guardDown = NonstopBehavior("guard_down")
function K.guardDown.init()
  local w = world
  -- The motion library has guard_down_left and guard_down_right: the side where the ball will
  -- cross the robot's y axis (the side the ball is on, if it is not coming).
  local y = K.crossing(w, 0, math.huge, math.huge) or w.ball.y
  local side = y >= 0 and "left" or "right"
  memory.guardSide = side
  K.guardDown.setState("dive")
end
function K.guardDown.dive()
  trot.motion("guard_down_" .. memory.guardSide)
  if (world.motion.finished and K.guardDown.timeInState() > 0.1) or K.guardDown.timeInState() > 1.5 then
    K.guardDown.setState("finish")
  end
end

-- Stands up on the side it dived to, stretching the front leg up (guard_up_left/right).
K.guardUp = NonstopBehavior("guard_up")
function K.guardUp.init()
  memory.guardUp = "guard_up_" .. (memory.guardSide or "left")
  K.guardUp.setState("rise")
end
function K.guardUp.rise()
  trot.motion(memory.guardUp)
  if (world.motion.finished and K.guardUp.timeInState() > 0.1) or K.guardUp.timeInState() > 1.5 then
    K.guardUp.setState("finish")
  end
end

K.guardCombo = ComboBehavior("guard_combo", K.guardDown, K.guardUp)

K.approachGuardCombo = ComboBehavior("approachguard_combo", K.guardDown, K.guardUp)

-- Is the ball coming at the goal fast enough to dive? (distance and speed, 6.3.3)
-- The dive holds the ball from 0.3 s to 1.0 s after it starts (guard_down's contact phase,
-- data/motions): a ball due within 20 frames (0.8 s) is blocked even if it comes a little late.
K.diveMinSpeed = 8      -- mm per frame towards the robot
K.diveMaxFrames = 20
K.diveWithinMm = 450
K.diveBallWithinMm = 1500
function K.shotComing(w)
  return w.ball.distance < K.diveBallWithinMm and K.crossing(w, K.diveMinSpeed, K.diveMaxFrames, K.diveWithinMm) ~= nil
end

return K
