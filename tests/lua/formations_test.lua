-- NUbots formations: the ball's half picks the formation, the chaser takes the position nearest
-- the ball, the others the least total travel.
local F = require("lib.formations")
local roles = require("lib.roles")

check = Behavior("check")
function check.init()
  assert(F.formation("sweeper", -100) == "D_sweeper", "defensive half -> D")
  assert(F.formation("sweeper", 100) == "O_sweeper", "offensive half -> O")
  assert(F.formation("hold", 2000) == "D_aggressive", "hold stays defensive")
  assert(#F.strategyOrder == 6, "six strategies")
  for name, s in pairs(F.strategies) do
    assert(F.formations[s.defensive] and F.formations[s.offensive], "strategy " .. name .. " names formations")
  end
  -- O_normal = GK, CB, LF, RF. Robot 2 near LF, robot 3 near RF, robot 4 near CB; no chaser.
  local lf, rf, cb = F.positions.LF, F.positions.RF, F.positions.CB
  local robots = {
    { id = 2, x = lf.x + 100, y = lf.y }, { id = 3, x = rf.x, y = rf.y - 100 }, { id = 4, x = cb.x, y = cb.y + 50 },
  }
  local a = F.assign("O_normal", robots, nil)
  assert(a[2] == "LF" and a[3] == "RF" and a[4] == "CB", "least travel keeps everyone near home")
  -- Swapped places: still least travel.
  robots[1].x, robots[1].y, robots[2].x, robots[2].y = rf.x, rf.y, lf.x, lf.y
  a = F.assign("O_normal", robots, nil)
  assert(a[2] == "RF" and a[3] == "LF", "least travel swaps positions")
  -- The chaser (robot 4) takes the position nearest the ball, even if far from it.
  a = F.assign("O_normal", robots, 4, rf.x + 50, rf.y)
  assert(a[4] == "RF", "chaser takes the position nearest the ball")
  assert(a[2] ~= "RF" and a[3] ~= "RF" and a[2] ~= a[3], "others share the rest")
  -- The modified ball distance: turning and not seeing the ball cost extra.
  assert(roles.staticRole(1) == "goalie" and roles.staticRole(2) == "defender", "static roles")
  check.setState("finish")
end
