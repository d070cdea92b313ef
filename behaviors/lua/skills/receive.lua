-- Receiving a rolling ball with the trap (Jolly Pochie ch. 4): face the ball, decide every 40 ms
-- whether to start the trap (the learner's greedy decision, or hand-timed: the ball's time to
-- arrival under the trap's catch time), play `trap` then `prejudge`, and read the chest PSD. A
-- held ball is turned towards the opponent goal and shot (the shot after catch). Settings come
-- from behavior.trap.* through trot.trap.
local ball = require("skills.ball")

local K = {}

K.decisionS = 0.04      -- the learner decides every 40 ms (ch. 4.4)
K.framesPerS = 25       -- world.ball.vx, vy are mm per frame
K.reachMm = 90          -- the trap's reach sideways (trap.motion: reach 90)
K.maxDistanceMm = 2000  -- the learner's range of x
K.lostS = 0.5           -- a ball unseen this long ends the reception
K.motionTimeoutS = 1.0  -- a motion that does not report finished by then is over
K.arrivalTicks = 2      -- ticks in a row a ball must look like an arrival
K.stillTicks = 12       -- ticks in a row the ball stops coming nearer before the reception ends
K.sideGain = 4.0        -- mm/s of side step per mm the ball's path passes beside the robot

K.chestMm = 150          -- the chest PSD, ahead of the body centre: the learner's x counts from it

-- The learner's state: the ball's distance ahead of the chest (mm) and its change per 40 ms step
-- (mm, negative when it comes nearer), from the ball model in the robot frame.
function K.state(w)
  local b = w.ball
  return math.max(0, b.x - K.chestMm), b.vx * K.decisionS * K.framesPerS
end

-- The interception model: seconds until the ball reaches the chest, and where it crosses the
-- robot's lateral axis (mm); nil when it does not come nearer.
function K.arrival(w)
  local b = w.ball
  if b.vx >= 0 then return nil end
  local frames = math.max(0, b.x - K.chestMm) / -b.vx
  return frames / K.framesPerS, b.y + b.vy * b.x / -b.vx
end

-- A ball worth receiving: seen, in range, rolling at the robot faster than trot.trap.arrivalSpeed()
-- and crossing within reach.
function K.arriving(w)
  local b = w.ball
  if not b.seen or b.distance > K.maxDistanceMm or b.x <= 0 then return false end
  local t, y = K.arrival(w)
  if t == nil then return false end
  local speed = math.sqrt(b.vx * b.vx + b.vy * b.vy) * K.framesPerS
  return speed > trot.trap.arrivalSpeed() and math.abs(y) < K.reachMm
end

-- True when the trap should start now.
function K.shouldTrap(w)
  local x, dx = K.state(w)
  if trot.trap.timing() == "learned" then
    return trot.trap.decide(math.min(x, K.maxDistanceMm), math.max(-200, math.min(200, dx))) == "trap"
  end
  local t = K.arrival(w)
  return t ~= nil and t < trot.trap.catchTime()
end

local function clamp(v, lo, hi) return math.max(lo, math.min(hi, v)) end

K.receive = NonstopBehavior("receive")
function K.receive.init()
  memory.trapHeld = nil
  memory.trapMotionSeen = false
  memory.trapNextDecision = 0
  memory.trapStill = 0
  K.receive.setState("face")
end
function K.receive.face()
  local w = world
  memory.trapStill = (w.ball.vx < 0 and w.ball.seen) and 0 or (memory.trapStill or 0) + 1
  if w.ball.age > K.lostS or memory.trapStill > K.stillTicks then
    memory.trapHeld = false
    K.receive.setState("finish")
    return
  end
  -- Face the ball and step sideways into its path, so that it arrives in front of the chest.
  local _, cross = K.arrival(w)
  trot.walk(0, clamp(K.sideGain * (cross or 0), -200, 200), clamp(2.0 * w.ball.bearing, -1.0, 1.0))
  trot.lookAt(w.ball.x, w.ball.y)
  if K.receive.timeInState() < memory.trapNextDecision then return end
  memory.trapNextDecision = K.receive.timeInState() + K.decisionS - 0.001
  if w.ball.seen and K.shouldTrap(w) then
    trot.motion("trap")
    K.receive.setState("trap")
  end
end
-- Plays motion `name` until the motion engine has played it and reports it finished or has left
-- it (to stand), then calls done.
local function playThen(name, done)
  return function()
    trot.motion(name)
    local m = world.motion
    if m.name == name then memory.trapMotionSeen = true end
    local over = memory.trapMotionSeen and (m.finished or m.name ~= name)
    if over or K.receive.timeInState() > K.motionTimeoutS then
      memory.trapMotionSeen = false
      done()
    end
  end
end
K.receive.trap = playThen("trap", function() K.receive.setState("judge") end)
K.receive.judge = playThen("prejudge", function()
  local psd = world.psd
  memory.trapHeld = psd.chestValid and psd.chestMm <= trot.trap.heldMm()
  K.receive.setState("finish")
end)

-- With the ball held: turn to the opponent goal and shoot it.
K.afterTrap = ComboBehavior("afterTrap", ball.turnWithBall, ball.shotAfterCatch)

-- The strategy's choice: the shot after a held trap, a reception when a ball is arriving, else
-- nil. Both are non-stop, so once started they run to their end whatever the strategy returns.
function K.select(w)
  if memory.trapHeld then
    memory.trapHeld = nil
    return K.afterTrap
  end
  -- The ball model's velocity of a lying ball is noisy: only a ball that keeps rolling at the
  -- robot, seen nearer each tick, is taken for an arrival.
  local d = w.ball.distance
  local nearer = w.ball.seen and memory.trapLastDistance ~= nil and d < memory.trapLastDistance
  memory.trapLastDistance = w.ball.seen and d or nil
  memory.trapArriving = (K.arriving(w) and nearer) and (memory.trapArriving or 0) + 1 or 0
  if memory.trapArriving >= K.arrivalTicks then return K.receive end
  return nil
end

return K
