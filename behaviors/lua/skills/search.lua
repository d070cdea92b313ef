-- Ball search of Jolly Pochie 6.1.1: SearchWalk, SearchDown, SearchTurn; and the goalie's
-- SearchTurnLeft/Right and searchBall (6.3.2).
local field = require("lib.field")

local K = {}

-- Turns towards where the ball was last seen (memory.lastBallBearing), else left.
local function turnSign()
  local b = memory.lastBallBearing or 1
  return b >= 0 and 1 or -1
end

K.searchDown = Behavior("SearchDown")
function K.searchDown.init() K.searchDown.setState("swing") end
function K.searchDown.swing()
  trot.stand()
  trot.headScan(1)  -- low sweep under the head
  if K.searchDown.timeInState() > 1.5 then K.searchDown.setState("finish") end
end

K.searchTurn = Behavior("SearchTurn")
function K.searchTurn.init() K.searchTurn.setState("turn") end
function K.searchTurn.turn()
  trot.walk(0, 0, 1.2 * turnSign())
  trot.head(0, -0.3)
  if K.searchTurn.timeInState() > 5.5 then K.searchTurn.setState("finish") end
end

-- Walks from one side of the field to the other, scanning.
K.searchWalk = Behavior("SearchWalk")
function K.searchWalk.init()
  memory.searchSide = memory.searchSide or 1
  K.searchWalk.setState("walk")
end
function K.searchWalk.walk()
  local tx = math.max(-1500, math.min(1500, world.self.x))
  local d = trot.walkTo(tx, memory.searchSide * 1200, memory.searchSide * math.pi / 2)
  trot.headScan(0)
  if d < 200 then memory.searchSide = -memory.searchSide end
end

-- The 2006 order: swing the head once, then turn (then walk, from the strategy).
K.search = ComboBehavior("search", K.searchDown, K.searchTurn)

local function goalieTurn(name, sign)
  local b = Behavior(name)
  function b.init() b.setState("turn") end
  function b.turn()
    trot.walk(0, 0, 1.0 * sign)
    trot.headScan(0)
    if b.timeInState() > 3 then b.setState("finish") end
  end
  return b
end
K.searchTurnLeft = goalieTurn("SearchTurnLeft", 1)
K.searchTurnRight = goalieTurn("SearchTurnRight", -1)

K.searchBall = Behavior("searchBall")
function K.searchBall.init() K.searchBall.setState("look") end
function K.searchBall.look()
  trot.walkTo(field.ownGoal.x + 200, 0, 0)
  trot.headScan(0)
end

-- Remembers where the ball was, for the turn direction.
function K.note(w)
  if w.ball.seen then memory.lastBallBearing = w.ball.bearing end
end

return K
