-- NUbots 2006 positions, formations and high-level strategies, position switching by least
-- total travel. The paper's positions are in cm on a 6 m x 4 m frame; GK and LF are given there
-- (GK <-265, 0>, LF <150, 80>), the others follow the same pattern, scaled to this field (mm).
local field = require("lib.field")

local M = {}
local sx, sy = field.halfLength / 300, field.halfWidth / 200

local function pos(x, y) return { x = x * sx, y = y * sy } end
M.positions = {
  GK = pos(-265, 0), SW = pos(-200, 0),
  LB = pos(-150, 80), CB = pos(-130, 0), RB = pos(-150, -80),
  LF = pos(150, 80), CF = pos(120, 0), RF = pos(150, -80),
}

-- Position ids for the team message (TeamMessageFields.formationPosition).
M.positionIds = { GK = 0, SW = 1, LB = 2, CB = 3, RB = 4, LF = 5, CF = 6, RF = 7 }

-- Formations: the keeper and three field positions.
M.formations = {
  D_normal = { "GK", "LB", "RB", "CF" },
  O_normal = { "GK", "CB", "LF", "RF" },
  D_sweeper = { "GK", "SW", "CB", "CF" },
  O_sweeper = { "GK", "SW", "LF", "RF" },
  D_aggressive = { "GK", "CB", "LB", "RB" },
  O_aggressive = { "GK", "CF", "LF", "RF" },
}

-- The six strategies: <defensive formation, offensive formation>.
M.strategies = {
  normal = { defensive = "D_normal", offensive = "O_normal" },
  sweeper = { defensive = "D_sweeper", offensive = "O_sweeper" },
  aggressive = { defensive = "D_aggressive", offensive = "O_aggressive" },
  offensive = { defensive = "D_sweeper", offensive = "O_aggressive" },
  defensive = { defensive = "D_aggressive", offensive = "O_normal" },
  hold = { defensive = "D_aggressive", offensive = "D_aggressive" },
}
M.strategyOrder = { "normal", "sweeper", "aggressive", "offensive", "defensive", "hold" }

function M.strategyIndex(name)
  for i, n in ipairs(M.strategyOrder) do if n == name then return i end end
  error("unknown strategy '" .. tostring(name) .. "'", 2)
end

-- NUbots 3.5: the ball's half picks the formation.
function M.formation(strategyName, ballX)
  local s = M.strategies[strategyName]
  if s == nil then error("unknown strategy '" .. tostring(strategyName) .. "'", 2) end
  if ballX ~= nil and ballX > 0 then return s.offensive end
  return s.defensive
end

local function permutations(n)
  local out, used, cur = {}, {}, {}
  local function rec(k)
    if k > n then out[#out + 1] = { table.unpack(cur) } return end
    for i = 1, n do
      if not used[i] then
        used[i], cur[k] = true, i
        rec(k + 1)
        used[i] = false
      end
    end
  end
  rec(1)
  return out
end
local perms = { [0] = { {} }, [1] = permutations(1), [2] = permutations(2), [3] = permutations(3) }

-- Assigns the formation's field positions to robots. `robots` is a list of {id, x, y}; the
-- chaser (id `chaser`, may be nil) takes the position nearest the ball, the others the
-- assignment with the least total travel. Returns id -> position name.
function M.assign(formationName, robots, chaser, ballX, ballY)
  local names = {}
  for i = 2, 4 do names[#names + 1] = M.formations[formationName][i] end
  local result = {}
  local rest = {}
  for _, r in ipairs(robots) do
    if r.id == chaser and ballX ~= nil then
      local best, bestD = nil, math.huge
      for i, n in ipairs(names) do
        local p = M.positions[n]
        local d = field.dist(p.x, p.y, ballX, ballY)
        if d < bestD then best, bestD = i, d end
      end
      result[r.id] = names[best]
      table.remove(names, best)
    else
      rest[#rest + 1] = r
    end
  end
  while #rest > #names do table.remove(rest) end  -- more robots than positions: extras keep none
  local bestCost, bestPerm = math.huge, nil
  for _, perm in ipairs(perms[#rest] or permutations(#rest)) do
    local cost = 0
    for k, r in ipairs(rest) do
      local p = M.positions[names[perm[k]]]
      cost = cost + field.dist(r.x, r.y, p.x, p.y)
    end
    if cost < bestCost then bestCost, bestPerm = cost, perm end
  end
  if bestPerm then
    for k, r in ipairs(rest) do result[r.id] = names[bestPerm[k]] end
  end
  return result
end

-- Static positions by player number, for play without team communication (UChile's lesson):
-- players spread over fixed homes instead of collapsing onto one equilibrium.
M.staticPosition = { [1] = "GK", [2] = "CB", [3] = "LF", [4] = "RF" }

return M
