-- Potential fields for positioning and approaching (UChile1 and NUbots 2006).
-- Objects: points, lines (infinite), segments and rectangles. Two forms:
--   "inverse"  (UChile1, eq. 1): VF(x) = W (x - o) / |x - o|^2; W > 0 repels, W < 0 attracts.
--              Lines, segments and rectangles use the nearest point of the object (the paper
--              integrates eq. 1 over them; the nearest point keeps the direction and the 1/d fall).
--   "gaussian" (NUbots): potential alpha * exp(-d^2 / (2 sigma^2)); alpha > 0 attracts, alpha < 0
--              repels; the force is its gradient.
-- Evaluated in Lua: a field of ~15 objects costs a few microseconds (bench/behaviors).
local P = {}

local function nearestOnSegment(x, y, ax, ay, bx, by)
  local dx, dy = bx - ax, by - ay
  local len2 = dx * dx + dy * dy
  if len2 == 0 then return ax, ay end
  local t = ((x - ax) * dx + (y - ay) * dy) / len2
  if t < 0 then t = 0 elseif t > 1 then t = 1 end
  return ax + t * dx, ay + t * dy
end

local function nearestOnLine(x, y, ax, ay, bx, by)
  local dx, dy = bx - ax, by - ay
  local len2 = dx * dx + dy * dy
  if len2 == 0 then return ax, ay end
  local t = ((x - ax) * dx + (y - ay) * dy) / len2
  return ax + t * dx, ay + t * dy
end

local function nearestOnRect(x, y, r)
  local nx = math.max(r.x1, math.min(r.x2, x))
  local ny = math.max(r.y1, math.min(r.y2, y))
  return nx, ny
end

-- The point of the object nearest to (x, y).
function P.nearest(o, x, y)
  local k = o.kind
  if k == "point" then return o.x, o.y end
  if k == "segment" then return nearestOnSegment(x, y, o.ax, o.ay, o.bx, o.by) end
  if k == "line" then return nearestOnLine(x, y, o.ax, o.ay, o.bx, o.by) end
  if k == "rect" then return nearestOnRect(x, y, o) end
  error("potential: unknown object kind '" .. tostring(k) .. "'", 3)
end

-- Constructors. `form` is "inverse" (weight w) or "gaussian" (alpha, sigma).
function P.point(x, y, form, a, sigma) return { kind = "point", x = x, y = y, form = form, a = a, sigma = sigma } end
function P.segment(ax, ay, bx, by, form, a, sigma)
  return { kind = "segment", ax = ax, ay = ay, bx = bx, by = by, form = form, a = a, sigma = sigma }
end
function P.line(ax, ay, bx, by, form, a, sigma)
  return { kind = "line", ax = ax, ay = ay, bx = bx, by = by, form = form, a = a, sigma = sigma }
end
function P.rect(x1, y1, x2, y2, form, a, sigma)
  return { kind = "rect", x1 = math.min(x1, x2), y1 = math.min(y1, y2), x2 = math.max(x1, x2), y2 = math.max(y1, y2),
           form = form, a = a, sigma = sigma }
end

-- Force of one object at (x, y).
function P.force1(o, x, y)
  local nx, ny = P.nearest(o, x, y)
  local dx, dy = x - nx, y - ny
  local d2 = dx * dx + dy * dy
  if o.form == "inverse" then
    if d2 < 1 then d2 = 1 end
    return o.a * dx / d2, o.a * dy / d2
  end
  -- Gaussian: F = -grad(alpha exp(-d^2/2s^2)) pointing up the potential for alpha > 0.
  local s2 = o.sigma * o.sigma
  local g = o.a * math.exp(-d2 / (2 * s2)) / s2
  return -g * dx, -g * dy
end

function P.force(objects, x, y)
  local fx, fy = 0.0, 0.0
  for k = 1, #objects do
    local ox, oy = P.force1(objects[k], x, y)
    fx, fy = fx + ox, fy + oy
  end
  return fx, fy
end

-- Follows the force from (x, y) for `steps` steps of `stepMm`: where the robot should head.
function P.descend(objects, x, y, stepMm, steps)
  for _ = 1, steps or 1 do
    local fx, fy = P.force(objects, x, y)
    local n = math.sqrt(fx * fx + fy * fy)
    if n < 1e-9 then break end
    x, y = x + stepMm * fx / n, y + stepMm * fy / n
  end
  return x, y
end

-- The field's borders as repulsive segments (NUbots: low sigma, high alpha keeps robots on).
function P.borders(field, alpha, sigma)
  local hx, hy = field.halfLength, field.halfWidth
  return {
    P.segment(-hx, hy, hx, hy, "gaussian", -alpha, sigma),
    P.segment(-hx, -hy, hx, -hy, "gaussian", -alpha, sigma),
    P.segment(-hx, -hy, -hx, hy, "gaussian", -alpha, sigma),
    P.segment(hx, -hy, hx, hy, "gaussian", -alpha, sigma),
  }
end

return P
