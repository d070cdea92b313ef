-- Attacker of Jolly Pochie 6.1 as if-then rules: processes search, approach, shoot, support,
-- localize. "active" may use search/approach/shoot; "passive" (another teammate chases) only
-- search and support, so one attacker approaches the ball. AtFG for games, AtMAX for the
-- penalty shoot-out (one strong shot, careful approach).
local field = require("lib.field")
local search = require("skills.search")
local ball = require("skills.ball")
local positioning = require("skills.positioning")

local A = {}

A.localizeBelow = 0.25  -- pose confidence that calls localize explicitly

local function ballKnown(w) return field.ball(w) ~= nil end

-- Which of search's behaviours: swing and turn first, then walk the field.
local function searchProcess(w)
  if w.ball.age > 8 then return search.searchWalk end
  return search.search
end

function A.AtFG(w, active)
  search.note(w)
  -- A fresh own ball needs no self pose: go for it (localize only when the ball is not known).
  local own = ball.ownBallFresh(w)
  if not own and w.self.confidence < A.localizeBelow then return positioning.localize end
  if not own and not ballKnown(w) then return searchProcess(w) end
  if not active then return positioning.support end
  -- A ball in the own penalty area is the goalie's: a field player in there is an illegal
  -- defender. Wait in front of the area for the clearance.
  local bx, by = field.ball(w)
  if bx ~= nil and field.inOwnPenaltyArea(bx, by, 0) then return positioning.support end
  -- The catch-and-turn of 6.1.3 (ball.shootAfterCatch) needs the ball to stay under the chin
  -- while the robot turns, which the simulator does not model after the catch's contact phase:
  -- the attacker shoots straight from the approach.
  if ball.canShoot(w) then return ball.shoot end
  return ball.approach
end

function A.AtMAX(w)
  search.note(w)
  if not ballKnown(w) then return searchProcess(w) end
  -- The strong shot is the chest shot: ball in the far centre area (x 200..270, |y| < 35).
  if ball.canShoot(w) and w.ball.x > 200 and math.abs(w.ball.y) < 35 then return ball.strongShot end
  return ball.carefulApproach
end

return A
