-- Shot selection of Jolly Pochie ch. 7: six shootable areas in front of the robot (near/far x
-- left/centre/right) times five directions = 30 shots, plus the shot after a catch. The motion
-- names follow "shot_<area>_<direction>"; until the motion engine publishes its shot table these
-- names are the contract (see behaviors/README.md).
local S = {}

S.nearMaxMm = 120       -- ball this close (robot frame x) is in a near area
S.farMaxMm = 220        -- beyond this no shot reaches
S.sideMm = 45           -- |y| beyond this is a left or right area
S.directions = { "left", "left_oblique", "forward", "right_oblique", "right" }
S.directionAngles = { math.pi / 2, math.pi / 4, 0, -math.pi / 4, -math.pi / 2 }

-- The area of a ball at robot-frame (x, y), or nil when no shot reaches it.
function S.area(x, y)
  if x < 0 or x > S.farMaxMm or math.abs(y) > 2 * S.sideMm + 40 then return nil end
  local depth = x <= S.nearMaxMm and "N" or "F"
  local side = y > S.sideMm and "L" or (y < -S.sideMm and "R" or "C")
  return depth .. side
end

-- The direction (index and name) closest to a target bearing (rad, robot frame).
function S.direction(bearing)
  local best, bestErr = 3, math.huge
  for i, a in ipairs(S.directionAngles) do
    local e = math.abs(bearing - a)
    if e < bestErr then best, bestErr = i, e end
  end
  return best, S.directions[best]
end

-- The shot for a ball at (x, y) towards `bearing`, or nil when the ball is out of reach.
function S.select(x, y, bearing)
  local area = S.area(x, y)
  if area == nil then return nil end
  local _, dir = S.direction(bearing)
  return "shot_" .. area .. "_" .. dir
end

S.afterCatch = "shot_after_catch"
S.strong = "shot_strong_forward"  -- AtMAX: one strong shot in the penalty shoot-out
S.catch = "catch"

return S
