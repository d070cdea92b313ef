-- Potential fields: both forms, every object kind.
local P = require("lib.potential")
local field = require("lib.field")

local function near(a, b, eps, what)
  assert(math.abs(a - b) <= eps, string.format("%s: %g is not %g", what, a, b))
end

check = Behavior("check")
function check.init()
  -- UChile eq. 1: W (x - o) / |x - o|^2; W > 0 repels.
  local fx, fy = P.force1(P.point(0, 0, "inverse", 1000), 100, 0)
  near(fx, 10, 1e-9, "inverse repulsion x")
  near(fy, 0, 1e-9, "inverse repulsion y")
  fx = P.force1(P.point(0, 0, "inverse", -1000), 200, 0)
  near(fx, -5, 1e-9, "inverse attraction falls as 1/d")
  -- NUbots Gaussian: alpha > 0 attracts, strongest at sigma.
  local g1 = P.force1(P.point(0, 0, "gaussian", 1, 100), 100, 0)
  local g2 = P.force1(P.point(0, 0, "gaussian", 1, 100), 300, 0)
  assert(g1 < 0 and g2 < 0, "gaussian attracts towards the point")
  assert(math.abs(g1) > math.abs(g2), "gaussian decays with distance")
  near(g1, -math.exp(-0.5) / 100, 1e-12, "gaussian gradient at sigma")
  -- Segment: nearest point is the end beyond it, the foot inside it.
  local sx, sy = P.nearest(P.segment(0, 0, 100, 0, "inverse", 1), 200, 50)
  near(sx, 100, 1e-9, "segment end x")
  near(sy, 0, 1e-9, "segment end y")
  sx = P.nearest(P.segment(0, 0, 100, 0, "inverse", 1), 40, 50)
  near(sx, 40, 1e-9, "segment foot")
  -- Line: infinite, the foot even beyond the ends.
  sx = P.nearest(P.line(0, 0, 100, 0, "inverse", 1), 400, 50)
  near(sx, 400, 1e-9, "line foot")
  -- Rectangle: inside is distance 0, outside the clamp.
  local rx, ry = P.nearest(P.rect(0, 0, 100, 100, "inverse", 1), 150, 50)
  near(rx, 100, 1e-9, "rect x")
  near(ry, 50, 1e-9, "rect y")
  -- Borders keep a robot on the field: near the left line it is pushed inwards (-y).
  local bx, by = P.force(P.borders(field, 6, 150), 0, 1750)
  assert(by < 0 and math.abs(bx) < 1e-9, "the border pushes inwards")
  -- Descending an attractor walks towards it.
  local x, y = P.descend({ P.point(1000, 0, "inverse", -500) }, 0, 0, 100, 3)
  near(x, 300, 1e-6, "descend x")
  near(y, 0, 1e-6, "descend y")
  check.setState("finish")
end
