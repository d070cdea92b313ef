-- Shot selection of Jolly Pochie ch. 7: six shootable areas in front of the robot (near/far x
-- left/centre/right) times five directions = 30 shots, plus the shot after a catch. The areas
-- and names are the motion library's (motion/include/trot/motion/shot_selection.hpp,
-- data/motions/make_motions.py): ball centre in the robot frame, near x 140..200 mm, far
-- 200..270 mm; left y 35..95, centre -35..35, right -95..-35; motions "shot_<area>_<direction>"
-- with the area in lower case (e.g. shot_nl_left_oblique).
local S = {}

S.nearMinMm = 140       -- closer than this the ball is under the chest: no shot
S.nearMaxMm = 200       -- ball this close (robot frame x) is in a near area
S.farMaxMm = 270        -- beyond this no shot reaches
S.sideMm = 35           -- |y| beyond this is a left or right area
S.sideMaxMm = 95        -- |y| beyond this no shot reaches
S.directions = { "left", "left_oblique", "forward", "right_oblique", "right" }
S.directionAngles = { math.pi / 2, math.pi / 4, 0, -math.pi / 4, -math.pi / 2 }

-- The area ("nl", "nc", "nr", "fl", "fc", "fr") of a ball at robot-frame (x, y), or nil when no
-- shot reaches it.
function S.area(x, y)
  if x < S.nearMinMm or x > S.farMaxMm or math.abs(y) > S.sideMaxMm then return nil end
  local depth = x <= S.nearMaxMm and "n" or "f"
  local side = y > S.sideMm and "l" or (y < -S.sideMm and "r" or "c")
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

S.afterCatch = "chest_shot_after_catch"
S.strong = "chest_shot"  -- AtMAX: one strong shot (the chest shot) in the penalty shoot-out
S.catch = "catch"

return S
