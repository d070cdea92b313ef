-- Role assignment. UChile1: the goalie is fixed; attacker, supporter and defender change by
-- position, and defender and attacker pass through supporter. NUbots: the robot with the lowest
-- modified ball distance chases, with no negotiation. Without team communication every robot
-- falls back to a static role by player number.
local field = require("lib.field")

local R = {}

R.commTimeoutS = 2.0
-- The current chaser keeps chasing unless clearly beaten. In a match the chaser's distance
-- swings by several hundred mm while it curves round the ball and its pose wobbles; 250 mm
-- swapped the chaser every half second, and neither robot reached the ball.
R.chaseHysteresisMm = 600
R.unseenPenaltyMm = 600     -- a robot that does not see the ball itself is a worse chaser
R.turnPenaltyMmPerRad = 150 -- turning to the ball costs like walking this far
R.notChasingMm = 1.0e6      -- what a robot that will not chase (a goalie at home) reports
R.fallenPenaltyMm = 5000

-- NUbots' bvrMessage: distance to the ball, adjusted for what it takes to get there.
function R.modifiedBallDistance(w, chasing)
  local bx, by, whose = field.ball(w)
  if bx == nil then return 1.0e6 end
  local d = field.dist(w.self.x, w.self.y, bx, by)
  local bearing = math.atan(by - w.self.y, bx - w.self.x) - w.self.theta
  d = d + R.turnPenaltyMmPerRad * math.abs(field.wrap(bearing))
  if whose ~= "own" then d = d + R.unseenPenaltyMm end
  if chasing then d = d - R.chaseHysteresisMm end
  return math.max(d, 0)
end

-- Teammates whose messages are fresh, excluding the goalie when `fieldOnly`.
function R.liveMates(w, fieldOnly)
  local out = {}
  for _, m in ipairs(w.teammates) do
    if m.age < R.commTimeoutS and m.player ~= w.self.player and not (fieldOnly and m.role == "goalie") then
      out[#out + 1] = m
    end
  end
  return out
end

function R.teamCommAlive(w) return #R.liveMates(w, false) > 0 end

-- Chasing allocation: true when this robot has the lowest modified ball distance.
function R.isChaser(w, myDistance)
  for _, m in ipairs(R.liveMates(w, false)) do
    if not m.fallen and (m.ballDistance < myDistance or (m.ballDistance == myDistance and m.player < w.self.player)) then
      return false
    end
  end
  return true
end

-- Ranks of own x among the field players (1 = nearest own goal).
local function rankFromOwnGoal(w, mates)
  local rank = 1
  for _, m in ipairs(mates) do if m.x < w.self.x then rank = rank + 1 end end
  return rank, #mates + 1
end

-- UChile1's transitions, applied once per cycle. `current` is the role held so far,
-- `chaser` whether this robot goes for the ball.
function R.next(w, current, chaser)
  if w.self.player == 1 then return "goalie" end
  local mates = R.liveMates(w, true)
  if #R.liveMates(w, false) == 0 then return R.staticRole(w.self.player) end
  local rank, count = rankFromOwnGoal(w, mates)
  local last = rank == 1
  local nearestOppGoal = rank == count
  local otherAttacker = false
  for _, m in ipairs(mates) do if m.role == "attacker" then otherAttacker = true end end
  if current == "defender" then
    if not last then return "supporter" end
    return "defender"
  elseif current == "attacker" then
    if not chaser and otherAttacker then return "supporter" end
    return "attacker"
  else -- supporter, or no role yet
    if last and count > 1 then return "defender" end
    if chaser or (nearestOppGoal and not otherAttacker) then return "attacker" end
    return "supporter"
  end
end

R.static = { [1] = "goalie", [2] = "defender", [3] = "attacker", [4] = "supporter" }
function R.staticRole(player) return R.static[player] or "supporter" end

return R
