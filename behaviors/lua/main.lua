-- The team's entry: `team` is the root strategy each decision cycle runs (config
-- behavior.lua.root), `penalty` the penalty shoot-out (AtMAX). Roles come from UChile1's rules
-- plus NUbots' chasing allocation; positions from NUbots' formations; the strategy from the
-- rule file rules/strategy_rules.lua.
local field = require("lib.field")
local roles = require("lib.roles")
local formations = require("lib.formations")
local rules = require("rules.strategy_rules")
local attacker = require("strategies.attacker")
local defender = require("strategies.defender")
local goalie = require("strategies.goalie")
local positioning = require("skills.positioning")
local search = require("skills.search")
local ball = require("skills.ball")
local receive = require("skills.receive")

local roleColours = {
  goalie = { 0, 0, 1 }, attacker = { 1, 0, 0 }, supporter = { 1, 1, 0 }, defender = { 0, 1, 0 }, none = { 0, 0, 0 },
}

-- The first rule that holds, else the coaches' initial choice.
function chooseStrategy(g)
  for _, r in ipairs(rules.rules) do
    if r.when(g) then return r.strategy, r.name end
  end
  return rules.initial, "initial"
end

-- Without team communication (UChile1's lesson) each robot keeps a static role and home and
-- chases only in its own zone, so the team does not collapse onto the ball.
local function staticChase(w, role, bx, by)
  if bx == nil then return false end
  local d = field.dist(w.self.x, w.self.y, bx, by)
  if ball.ownBallFresh(w) and w.ball.distance < 500 then return true end  -- at its feet
  if role == "attacker" then return bx > -1200 or d < 600 end
  if role == "defender" then return bx < 0 and d < 1200 end
  if role == "supporter" then
    local home = formations.positions[formations.staticPosition[w.self.player] or "RF"]
    return d < 600 and (by >= 0) == (home.y >= 0) and bx > -1200
  end
  return false
end

local function homeFor(w, strategyName, chaser, bvr)
  local bx, by = field.ball(w)
  local formation = formations.formation(strategyName, bx)
  local robots = { { id = w.self.player, x = w.self.x, y = w.self.y } }
  local chaserId, best = chaser and w.self.player or nil, bvr
  for _, m in ipairs(roles.liveMates(w, true)) do
    robots[#robots + 1] = { id = m.player, x = m.x, y = m.y }
    if not chaser and (chaserId == nil or m.ballDistance < best) then chaserId, best = m.player, m.ballDistance end
  end
  local assigned = formations.assign(formation, robots, chaserId, bx, by)
  local name = assigned[w.self.player] or formations.staticPosition[w.self.player] or "CB"
  return formations.positions[name], name
end

function team(w)
  local g = w.game
  local player = w.self.player
  if g.penalized or g.state == "initial" or g.state == "finished" or g.state == "set" or g.state == "standby" then
    return positioning.standStill
  end
  if g.state == "ready" then
    local home = formations.positions[formations.staticPosition[player] or "CB"]
    memory.kickoffHome = { x = home.x, y = home.y }
    return positioning.kickoffPosition
  end

  local strategyName = chooseStrategy(g)
  local comm = roles.teamCommAlive(w)
  local bvr = roles.modifiedBallDistance(w, memory.chasing)
  local role, chaser, home, homeName
  if player == 1 then
    role, chaser, homeName = "goalie", false, "GK"
  elseif comm then
    chaser = roles.isChaser(w, bvr)
    role = roles.next(w, memory.role, chaser)
    home, homeName = homeFor(w, strategyName, chaser, bvr)
  else
    role = roles.staticRole(player)
    local bx, by = field.ball(w)
    chaser = staticChase(w, role, bx, by)
    homeName = formations.staticPosition[player] or "CB"
    home = formations.positions[homeName]
  end
  memory.role, memory.chasing = role, chaser
  -- The goalie only leaves its goal to clear; while it stays home it must not be the one the
  -- field players leave the ball to.
  if role == "goalie" and not memory.goalieClearing then bvr = roles.notChasingMm end
  trot.team{ role = role, chasing = chaser, modifiedBallDistance = bvr,
             strategy = formations.strategyIndex(strategyName) - 1,
             formationPosition = formations.positionIds[homeName] or 0 }
  local c = roleColours[role]
  trot.led(1, c[1], c[2], c[3])

  -- Off unless behavior.trap.in_play: then a field player receives a ball rolling at it.
  if role ~= "goalie" and trot.trap.inPlay() then
    local r = receive.select(w)
    if r ~= nil then return r end
  end
  if role == "goalie" then return goalie.strategy(w) end
  if role == "defender" then return defender.strategy(w, home, chaser) end
  if role == "attacker" then return attacker.AtFG(w, chaser) end
  -- supporter: goes for the ball when it is the chaser (and becomes attacker), or when its own
  -- fresh ball is within reach of a few steps (a loose ball next to it), else its home
  local grab = comm and ball.grabDistanceMm or ball.grabDistanceNoCommMm
  if chaser or (ball.ownBallFresh(w) and w.ball.distance < grab) then return attacker.AtFG(w, true) end
  if field.ball(w) == nil then return search.search end
  memory.home, memory.maxX = { x = home.x, y = home.y }, nil
  return positioning.position
end

function penalty(w)
  return attacker.AtMAX(w)
end
