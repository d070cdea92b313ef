-- Goalie of Jolly Pochie 6.3: position, search, guard and clear, as if-then rules over the
-- situations of Fig. 6.2-6.4; guard_combo = guard_down then guard_up. UChile1's "ball
-- reachable": inside the penalty area (+10 cm), or 50 cm closer than anyone and within 130 cm
-- of the goal.
local field = require("lib.field")
local search = require("skills.search")
local ball = require("skills.ball")
local goalie = require("skills.goalie")

local G = {}

G.positionedWithinMm = 250
G.diveAfterFrames = 2  -- consecutive frames that must see the shot coming

local function reachable(w, bx, by)
  if field.inOwnPenaltyArea(bx, by, 100) then return true end
  local mine = field.dist(w.self.x, w.self.y, bx, by)
  if field.dist(field.ownGoal.x, field.ownGoal.y, bx, by) > 1300 then return false end
  for _, m in ipairs(w.teammates) do
    if m.age < 2 and field.dist(m.x, m.y, bx, by) < mine + 500 then return false end
  end
  return true
end

function G.strategy(w)
  search.note(w)
  local positioned = field.dist(w.self.x, w.self.y, goalie.homeX, 0) < G.positionedWithinMm * 2
  local bx, by = field.ball(w)
  -- guard: only in front of the goal while watching the ball, and only once two frames in a row
  -- agree: right after a kick the tracker's speed runs high, and a dive on the first frame's
  -- prediction is over before the ball arrives.
  if w.ball.seen and goalie.shotComing(w) then
    memory.shotFrames = (memory.shotFrames or 0) + 1
  else
    memory.shotFrames = 0
  end
  if memory.shotFrames >= G.diveAfterFrames then
    if memory.goalieClearing then return goalie.approachGuardCombo end
    return goalie.guardCombo
  end
  -- clear: the ball is near the goalie or the goal. A ball right in front of the chest drops out
  -- of the camera's view for a moment, so a fresh one counts as seen. The clear is a plain shot
  -- (direction nearest the opponent goal): the catch-turn-shoot of 6.3 needs the ball to stay
  -- under the chin while turning, which the simulator does not model, so a ball the goalie walks
  -- up to would be left lying in the box for an opponent to push in.
  local fresh = w.ball.age < 0.5 and field.ownBallUsable(w)
  if fresh and bx ~= nil and reachable(w, bx, by) then
    memory.goalieClearing = true
    if ball.canShoot(w) then return ball.shoot end
    return ball.approach
  end
  memory.goalieClearing = false
  -- position / search
  if not positioned then return goalie.positioningSearch end  -- not-positioning
  if bx == nil then
    if w.ball.age < 4 and memory.lastBallBearing then
      return memory.lastBallBearing >= 0 and search.searchTurnLeft or search.searchTurnRight  -- turn-robot
    end
    return search.searchBall  -- search-for-ball
  end
  return goalie.guardPosition  -- positioning
end

return G
