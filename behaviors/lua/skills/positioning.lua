-- Positioning without the ball by potential fields (UChile1 "Position in the Field", NUbots
-- 3.6): attracted to the home position and (weakly) to the ball, repelled by teammates, the
-- keeper and the field borders. Also support (6.1.4) and localize (6.1.5).
local field = require("lib.field")
local potential = require("lib.potential")
local walking = require("lib.walking")

local K = {}

K.params = {
  home = { alpha = 3.0, sigma = 1800 },
  ball = { alpha = 0.6, sigma = 1200 },
  mate = { alpha = -2.0, sigma = 450 },
  border = { alpha = -6.0, sigma = 150 },
}

-- The field for a robot whose home is (hx, hy).
function K.fieldFor(w, hx, hy)
  local p = K.params
  local objects = potential.borders(field, -p.border.alpha, p.border.sigma)
  objects[#objects + 1] = potential.point(hx, hy, "gaussian", p.home.alpha, p.home.sigma)
  local bx, by = field.ball(w)
  if bx ~= nil then objects[#objects + 1] = potential.point(bx, by, "gaussian", p.ball.alpha, p.ball.sigma) end
  for _, m in ipairs(w.teammates) do
    if m.age < 2 and m.player ~= w.self.player then
      objects[#objects + 1] = potential.point(m.x, m.y, "gaussian", p.mate.alpha, p.mate.sigma)
    end
  end
  return objects
end

function K.walkField(w, hx, hy, maxX)
  local objects = K.fieldFor(w, hx, hy)
  local tx, ty = potential.descend(objects, w.self.x, w.self.y, 120, 3)
  if field.dist(w.self.x, w.self.y, hx, hy) < 150 then tx, ty = hx, hy end
  if maxX ~= nil then tx = math.min(tx, maxX) end
  tx, ty = field.clampToField(tx, ty)
  local bx, by = field.ball(w)
  local face = bx and math.atan(by - w.self.y, bx - w.self.x) or 0
  local d = trot.walkTo(tx, ty, face)
  if w.ball.seen then trot.lookAt(w.ball.x, w.ball.y) else trot.headScan(0) end
  return d
end

K.position = walking.behavior(Behavior("position"), function(w)
  local home = memory.home or { x = -1000, y = 0 }
  K.walkField(w, home.x, home.y, memory.maxX)
end)

-- Support: between the ball and the opponent goal, staying out of the chaser's way.
K.support = walking.behavior(Behavior("support"), function(w)
  local bx, by = field.ball(w)
  if bx == nil then bx, by = 0, 0 end
  local sx = math.min(bx + 900, field.halfLength - 600)
  local sy = by > 0 and by - 700 or by + 700
  K.walkField(w, sx, sy)
end)

-- Localize: stop and look around (6.1.5).
K.localize = NonstopBehavior("localize")
function K.localize.init() K.localize.setState("look") end
function K.localize.look()
  trot.stand()
  trot.headScan(2)
  -- Non-stop, so keep it short: in a match the pose is often poor, and a longer look loses the ball.
  if K.localize.timeInState() > 1.5 or world.self.confidence > 0.6 or world.ball.seen then K.localize.setState("finish") end
end

K.standStill = Behavior("standStill")
function K.standStill.init() K.standStill.setState("stand") end
function K.standStill.stand()
  trot.stand()
  if world.ball.seen then trot.lookAt(world.ball.x, world.ball.y) else trot.head(0, -0.2) end
end

-- Ready state: walk to the kick-off position (in the own half).
K.kickoffPosition = walking.behavior(Behavior("kickoffPosition"), function()
  local home = memory.kickoffHome or { x = -1000, y = 0 }
  trot.walkTo(math.min(home.x, -150), home.y, 0)
  trot.headScan(0)
end)

return K
