#include "trot/sim/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

namespace trot::sim {
namespace {
using V3 = std::array<double, 3>;

V3 rotateBack(const std::array<double, 9>& r, const V3& v) {
  return {r[0] * v[0] + r[3] * v[1] + r[6] * v[2], r[1] * v[0] + r[4] * v[1] + r[7] * v[2],
          r[2] * v[0] + r[5] * v[1] + r[8] * v[2]};
}
double focal(int pixels, double fov) { return static_cast<double>(pixels) / 2.0 / std::tan(fov / 2.0); }

std::array<double, 3> yuvFromRgb(double r, double g, double b) {
  return {0.299 * r + 0.587 * g + 0.114 * b, 128.0 - 0.169 * r - 0.331 * g + 0.5 * b,
          128.0 + 0.5 * r - 0.419 * g - 0.081 * b};
}

// Slab test for a ray against an axis-aligned box (in the box's own frame).
bool rayBox(const V3& o, const V3& d, const V3& half, double& tHit) {
  double t0 = 0.0;
  double t1 = 1e300;
  for (std::size_t i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (o[i] < -half[i] || o[i] > half[i]) return false;
      continue;
    }
    const double inv = 1.0 / d[i];
    double a = (-half[i] - o[i]) * inv;
    double b = (half[i] - o[i]) * inv;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  tHit = t0;
  return t0 > 0.0;
}
// One row of YUYV from per-pixel colour codes and light: Y = Y(colour) * light + noise, U and V
// averaged over the pixel pair with the light capped at 1, then (optionally) the 3-tap
// horizontal blur [1 2 1] / 4 on Y. `noise` holds (Y0, Y1, U, V) per pixel pair; `yuv` is
// (Y, U - 128, V - 128) by colour code. The restrict pointers let the byte stores not alias.
void shadeRow(const std::uint8_t* __restrict colour, const float* __restrict light, const float* __restrict noise,
              const std::array<float, 3>* __restrict yuv, std::int32_t* __restrict y, std::uint8_t* __restrict out,
              int w, bool blur) {
  auto level = [](float value) { return static_cast<std::int32_t>(std::min(std::max(value, 0.0F), 255.0F)); };
  for (int u = 0; u < w; u += 2) {
    const auto k = static_cast<std::size_t>(u);
    const float* n = noise + 2 * k;
    const auto& yuv0 = yuv[colour[k]];
    const auto& yuv1 = yuv[colour[k + 1]];
    const float l0 = light[k], l1 = light[k + 1];
    const float c0 = std::min(l0, 1.0F), c1 = std::min(l1, 1.0F);
    y[k] = level(yuv0[0] * l0 + n[0]);
    y[k + 1] = level(yuv1[0] * l1 + n[1]);
    out[2 * k + 1] = static_cast<std::uint8_t>(level(128.0F + 0.5F * (yuv0[1] * c0 + yuv1[1] * c1) + n[2]));
    out[2 * k + 3] = static_cast<std::uint8_t>(level(128.0F + 0.5F * (yuv0[2] * c0 + yuv1[2] * c1) + n[3]));
  }
  if (!blur || w < 3) {
    for (int u = 0; u < w; ++u) out[2 * u] = static_cast<std::uint8_t>(y[u]);
    return;
  }
  out[0] = static_cast<std::uint8_t>(y[0]);
  for (int u = 1; u + 1 < w; ++u) out[2 * u] = static_cast<std::uint8_t>((y[u - 1] + 2 * y[u] + y[u + 1] + 2) >> 2);
  out[2 * (w - 1)] = static_cast<std::uint8_t>(y[w - 1]);
}
}  // namespace

CameraView cameraLookingAt(double x, double y, double z, double yaw, double pitch) {
  CameraView c;
  c.position = {x, y, z};
  const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  // Rz(yaw) * Ry(pitch): pitch positive turns the optical axis down.
  c.rotation = {cy * cp, -sy, cy * sp, sy * cp, cy, sy * sp, -sp, 0.0, cp};
  return c;
}

bool project(const CameraView& camera, const std::array<double, 3>& point, double& u, double& v) {
  const V3 rel{point[0] - camera.position[0], point[1] - camera.position[1], point[2] - camera.position[2]};
  const V3 pc = rotateBack(camera.rotation, rel);
  if (pc[0] <= 1e-6) return false;
  u = camera.width / 2.0 - focal(camera.width, camera.fovX) * pc[1] / pc[0];
  v = camera.height / 2.0 - focal(camera.height, camera.fovY) * pc[2] / pc[0];
  return true;
}

Renderer::Renderer(const FieldModel& field, RenderOptions options, std::uint64_t seed)
    : field_(field), lines_(field.lines()), options_(options), rng_(Rng::stream(seed, 0x52454E44)) {
  auto set = [&](SymbolicColor c, double r, double g, double b) {
    const auto yuv = yuvFromRgb(r, g, b);
    yuvOf_[static_cast<std::size_t>(c)] = {static_cast<float>(yuv[0]), static_cast<float>(yuv[1] - 128.0),
                                           static_cast<float>(yuv[2] - 128.0)};
  };
  set(SymbolicColor::None, 150, 150, 155);  // the hall beyond the carpet
  set(SymbolicColor::White, 235, 235, 235);
  set(SymbolicColor::Green, 40, 140, 60);
  set(SymbolicColor::DarkBlue, 25, 40, 150);
  set(SymbolicColor::LightBlue, 80, 170, 230);
  set(SymbolicColor::Orange, 255, 120, 10);
  set(SymbolicColor::Yellow, 230, 210, 40);
  set(SymbolicColor::Red, 205, 30, 40);
  set(SymbolicColor::Pink, 240, 100, 175);
  set(SymbolicColor::Black, 25, 25, 25);
  buildGround();
  // Uniform noise in [-a, a]: 16 random bits per value, as one draw per pixel pair used to give.
  // kNoisePairs start offsets, plus a tail so that a row read from any of them never wraps.
  auto uniform = [](std::uint64_t bits, double amplitude) {
    return static_cast<float>((static_cast<double>(bits & 0xFFFF) / 32767.5 - 1.0) * amplitude);
  };
  noise_.resize(4 * (kNoisePairs + hal::kMaxCameraWidth / 2));
  for (std::size_t i = 0; i < noise_.size(); i += 4) {
    const std::uint64_t r = rng_.next();
    noise_[i] = uniform(r, options_.noiseY);
    noise_[i + 1] = uniform(r >> 16, options_.noiseY);
    noise_[i + 2] = uniform(r >> 32, options_.noiseUV);
    noise_[i + 3] = uniform(r >> 48, options_.noiseUV);
  }
}

void Renderer::buildGround() {
  extX_ = field_.halfLength() + field_.fringeEnd;
  extY_ = field_.halfWidth() + field_.fringeSide;
  const double extX = extX_, extY = extY_;
  groundW_ = static_cast<int>(std::ceil(2.0 * extX / kGroundCellMm));
  groundH_ = static_cast<int>(std::ceil(2.0 * extY / kGroundCellMm));
  groundLabel_.resize(static_cast<std::size_t>(groundW_) * static_cast<std::size_t>(groundH_));
  for (int j = 0; j < groundH_; ++j)
    for (int i = 0; i < groundW_; ++i) {
      const double x = -extX + (i + 0.5) * kGroundCellMm, y = -extY + (j + 0.5) * kGroundCellMm;
      groundLabel_[static_cast<std::size_t>(j) * static_cast<std::size_t>(groundW_) + static_cast<std::size_t>(i)] =
          static_cast<std::uint8_t>(groundColour(x, y));
    }
  // Hall lighting: brightest over the centre, dimmer towards the corners and the goals,
  // 1 - var * (0.5 - 0.5 * cos(pi x / extX) * cos(pi/2 y / extY)): one factor per cell column
  // and one per cell row.
  const double var = options_.lightingVariation;
  lightBase_ = static_cast<float>(1.0 - 0.5 * var);
  lightX_.resize(static_cast<std::size_t>(groundW_));
  lightY_.resize(static_cast<std::size_t>(groundH_));
  for (int i = 0; i < groundW_; ++i) {
    const double x = -extX + (i + 0.5) * kGroundCellMm;
    lightX_[static_cast<std::size_t>(i)] =
        static_cast<float>(0.5 * var * std::cos(std::numbers::pi * std::clamp(x / extX, -1.0, 1.0)));
  }
  for (int j = 0; j < groundH_; ++j) {
    const double y = -extY + (j + 0.5) * kGroundCellMm;
    lightY_[static_cast<std::size_t>(j)] =
        static_cast<float>(std::cos(0.5 * std::numbers::pi * std::clamp(y / extY, -1.0, 1.0)));
  }
}

float Renderer::lightAt(double x, double y) const {
  constexpr double kInvCell = 1.0 / kGroundCellMm;
  const auto gi = static_cast<std::size_t>(std::clamp((x + extX_) * kInvCell, 0.0, static_cast<double>(groundW_ - 1)));
  const auto gj = static_cast<std::size_t>(std::clamp((y + extY_) * kInvCell, 0.0, static_cast<double>(groundH_ - 1)));
  return lightBase_ + lightX_[gi] * lightY_[gj];
}

SymbolicColor Renderer::groundColour(double x, double y) const {
  if (std::abs(x) > field_.halfLength() + field_.fringeEnd || std::abs(y) > field_.halfWidth() + field_.fringeSide)
    return SymbolicColor::None;
  const double halfLine = field_.lineWidth / 2.0;
  const double r = std::hypot(x, y);
  if (std::abs(r - field_.centerCircleDiameter / 2.0) <= halfLine) return SymbolicColor::White;
  for (const auto& line : lines_) {
    const double ax = line.from.x, ay = line.from.y, bx = line.to.x, by = line.to.y;
    const double dx = bx - ax, dy = by - ay;
    const double len2 = dx * dx + dy * dy;
    const double s = len2 > 0.0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0) : 0.0;
    const double ex = ax + s * dx - x, ey = ay + s * dy - y;
    if (ex * ex + ey * ey <= halfLine * halfLine) return SymbolicColor::White;
  }
  return SymbolicColor::Green;
}

void Renderer::buildSolids(const Scene& scene, const CameraView& camera, VisibleObjects& visible) {
  solidCount_ = 0;
  visible.count = 0;
  auto candidate = [&](ObjectKind kind, int index, V3 position) {
    if (visible.count >= static_cast<int>(visible.objects.size())) return -1;
    auto& o = visible.objects[static_cast<std::size_t>(visible.count)];
    o = VisibleObject{kind, index, position, 0.0, 0.0, 0};
    if (!project(camera, position, o.u, o.v)) o.u = o.v = -1.0;
    return visible.count++;
  };
  auto add = [&](Solid s) {
    if (solidCount_ >= static_cast<int>(solids_.size())) return;
    // Screen rectangle from the eight corners of the solid's bounding box.
    // A box's own corners (turned by its yaw); a cylinder's or a sphere's axis-aligned bounding box.
    const bool box = s.shape == Solid::Shape::Box;
    const double ax = s.half[0], ay = box ? s.half[1] : s.half[0];
    const double cs = box ? s.cosYaw : 1.0, sn = box ? s.sinYaw : 0.0;
    const double z0 = s.shape == Solid::Shape::Cylinder
                          ? s.center[2]
                          : s.center[2] - (s.shape == Solid::Shape::Box ? s.half[2] : s.half[0]);
    const double z1 = s.shape == Solid::Shape::Cylinder
                          ? s.center[2] + s.half[2]
                          : s.center[2] + (s.shape == Solid::Shape::Box ? s.half[2] : s.half[0]);
    // The corners in the camera frame (x forward). The part in front of the near plane is the
    // hull of the corners in front and of the points where edges cross the plane, so a solid
    // beside the camera gets the screen strip it can reach, not the whole image.
    constexpr double kNear = 1.0;  // mm
    std::array<V3, 8> pc{};
    bool anyInFront = false;
    for (int c = 0; c < 8; ++c) {
      const double lx = (c & 1) ? ax : -ax, ly = (c & 2) ? ay : -ay;
      const V3 p{s.center[0] + cs * lx - sn * ly, s.center[1] + sn * lx + cs * ly, (c & 4) ? z1 : z0};
      pc[static_cast<std::size_t>(c)] = rotateBack(
          camera.rotation, {p[0] - camera.position[0], p[1] - camera.position[1], p[2] - camera.position[2]});
      anyInFront |= pc[static_cast<std::size_t>(c)][0] > kNear;
    }
    if (!anyInFront) return;
    const double fx = focal(camera.width, camera.fovX), fy = focal(camera.height, camera.fovY);
    double umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
    auto include = [&](const V3& q) {
      const double u = camera.width / 2.0 - fx * q[1] / q[0], v = camera.height / 2.0 - fy * q[2] / q[0];
      umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
    };
    for (int c = 0; c < 8; ++c) {
      const V3& q = pc[static_cast<std::size_t>(c)];
      if (q[0] > kNear) include(q);
      for (int bit = 1; bit < 8; bit <<= 1) {  // the three edges to corners with one more bit set
        if ((c & bit) != 0) continue;
        const V3& r = pc[static_cast<std::size_t>(c | bit)];
        if ((q[0] > kNear) == (r[0] > kNear)) continue;
        const double f = (kNear - q[0]) / (r[0] - q[0]);
        include({kNear, q[1] + f * (r[1] - q[1]), q[2] + f * (r[2] - q[2])});
      }
    }
    // Compared in double before converting: near the plane the projections are huge.
    const double maxU = camera.width - 1, maxV = camera.height - 1;
    s.u0 = static_cast<int>(std::clamp(std::floor(umin) - 1.0, 0.0, maxU + 1.0));
    s.u1 = static_cast<int>(std::clamp(std::ceil(umax) + 1.0, -1.0, maxU));
    s.v0 = static_cast<int>(std::clamp(std::floor(vmin) - 1.0, 0.0, maxV + 1.0));
    s.v1 = static_cast<int>(std::clamp(std::ceil(vmax) + 1.0, -1.0, maxV));
    if (s.u0 > s.u1 || s.v0 > s.v1) return;
    solids_[static_cast<std::size_t>(solidCount_++)] = s;
  };

  const double ballR = field_.ballDiameter / 2.0;
  const int ball = candidate(ObjectKind::Ball, 0, {scene.ballX, scene.ballY, ballR});
  add(Solid{Solid::Shape::Sphere, {scene.ballX, scene.ballY, ballR}, {ballR, 0, 0}, 1, 0, SymbolicColor::Orange, ball});

  for (int g = 0; g < 2; ++g) {
    const GoalModel& goal = field_.goals[static_cast<std::size_t>(g)];
    const double out = goal.x > 0 ? 1.0 : -1.0;  // the goal lies beyond its goal line
    const int id = candidate(ObjectKind::Goal, g, {goal.x, 0.0, goal.height / 2.0});
    const double wall = 10.0;
    const double backX = goal.x + out * (goal.depth - wall / 2.0);
    const double midX = goal.x + out * goal.depth / 2.0;
    add(Solid{Solid::Shape::Box,
              {backX, 0, goal.height / 2.0},
              {wall / 2.0, goal.width / 2.0, goal.height / 2.0},
              1,
              0,
              goal.colour,
              id});
    for (double side : {-1.0, 1.0})
      add(Solid{Solid::Shape::Box,
                {midX, side * (goal.width / 2.0 + wall / 2.0), goal.height / 2.0},
                {goal.depth / 2.0, wall / 2.0, goal.height / 2.0},
                1,
                0,
                goal.colour,
                id});
    add(Solid{Solid::Shape::Box,
              {midX, 0, goal.height - wall / 2.0},
              {goal.depth / 2.0, goal.width / 2.0, wall / 2.0},
              1,
              0,
              goal.colour,
              id});
  }

  for (std::size_t b = 0; b < field_.beacons.size(); ++b) {
    const auto& beacon = field_.beacons[b];
    const int id = candidate(ObjectKind::Beacon, static_cast<int>(b), {beacon.position.x, beacon.position.y, 0.0});
    Solid s{Solid::Shape::Cylinder,
            {beacon.position.x, beacon.position.y, 0.0},
            {field_.beaconRadius, 0.0, field_.beaconWhiteHeight + 2.0 * field_.beaconBandHeight},
            1,
            0,
            SymbolicColor::White,
            id};
    s.beacon = static_cast<int>(b);
    add(s);
  }

  for (std::size_t r = 0; r < scene.robots.size(); ++r) {
    const SceneRobot& robot = scene.robots[r];
    if (!robot.present || static_cast<int>(r) == scene.skipRobot) continue;
    const int id = candidate(ObjectKind::Robot, static_cast<int>(r), {robot.x, robot.y, 0.0});
    const double c = std::cos(robot.theta), s = std::sin(robot.theta);
    const SymbolicColor uniform = robot.uniform == Uniform::Red ? SymbolicColor::Red : SymbolicColor::DarkBlue;
    add(Solid{Solid::Shape::Box, {robot.x, robot.y, 150.0}, {150.0, 90.0, 45.0}, c, s, uniform, id});
    add(Solid{Solid::Shape::Box, {robot.x, robot.y, 55.0}, {120.0, 70.0, 50.0}, c, s, SymbolicColor::White, id});
    add(Solid{Solid::Shape::Box,
              {robot.x + 185.0 * c, robot.y + 185.0 * s, 235.0},
              {40.0, 40.0, 40.0},
              c,
              s,
              SymbolicColor::White,
              id});
  }
}

void Renderer::traceRow(const V3& o, const V3& base, const V3& step, int v, int w) {
  // The ground. A pixel's ray is base + column_[u] * step; it meets the carpet plane at
  // t = -o.z / d.z when it points down. Cell coordinates are affine in d / d.z, so one division
  // per pixel. Compared in double before converting: a ray grazing the horizon meets the ground
  // so far away that the cell index would overflow an int. Everything the loop reads is a local
  // first: its byte stores could alias any member.
  const double invCell = 1.0 / kGroundCellMm;
  const double gx = (o[0] + extX_) * invCell, gy = (o[1] + extY_) * invCell, gz = -o[2] * invCell, oz = o[2];
  const double bx = base[0], by = base[1], bz = base[2], sx = step[0], sy = step[1], sz = step[2];
  const float hallLight = static_cast<float>(1.0 - options_.lightingVariation);
  const float lightBase = lightBase_;
  const double maxI = groundW_, maxJ = groundH_;
  const auto cellsPerRow = static_cast<std::size_t>(groundW_);
  const std::uint8_t* const label = groundLabel_.data();
  const float* const lightX = lightX_.data();
  const float* const lightY = lightY_.data();
  const double* const column = column_.data();
  double* const rowT = rowT_.data();
  float* const rowLight = rowLight_.data();
  std::uint8_t* const rowColour = rowColour_.data();
  constexpr auto kNone = static_cast<std::uint8_t>(SymbolicColor::None);
  for (int u = 0; u < w; ++u) {
    const auto k = static_cast<std::size_t>(u);
    const double a = column[k];
    const double dz = bz + a * sz;
    if (dz >= 0.0) {  // at or above the horizon: the hall wall, nothing underneath
      rowT[k] = 1e300;
      rowColour[k] = kNone;
      rowLight[k] = 1.0F;
      continue;
    }
    const double q = 1.0 / dz;
    const double ci = gx + gz * (bx + a * sx) * q, cj = gy + gz * (by + a * sy) * q;
    rowT[k] = -oz * q;
    if (ci >= 0.0 && cj >= 0.0 && ci < maxI && cj < maxJ) {
      const auto i = static_cast<std::size_t>(ci), j = static_cast<std::size_t>(cj);
      rowColour[k] = label[j * cellsPerRow + i];
      rowLight[k] = lightBase + lightX[i] * lightY[j];
    } else {
      rowColour[k] = kNone;
      rowLight[k] = hallLight;
    }
  }
  rowObjectsFrom_ = w;
  rowObjectsTo_ = 0;

  // The solids over this row, in order; a hit replaces what is there only when strictly nearer.
  for (int s = 0; s < solidCount_; ++s) {
    const Solid& solid = solids_[static_cast<std::size_t>(s)];
    if (v < solid.v0 || v > solid.v1) continue;
    const int u1 = std::min(solid.u1, w - 1);
    if (solid.u0 > u1) continue;
    if (rowObjectsFrom_ > rowObjectsTo_) std::fill(rowObject_.begin(), rowObject_.begin() + w, std::int8_t{-1});
    rowObjectsFrom_ = std::min(rowObjectsFrom_, solid.u0);
    rowObjectsTo_ = std::max(rowObjectsTo_, u1 + 1);
    const auto object = static_cast<std::int8_t>(solid.object);
    const auto colour = static_cast<std::uint8_t>(solid.colour);
    const V3& e = solid.eye;
    switch (solid.shape) {
      case Solid::Shape::Sphere: {
        const double r = solid.half[0], invR = 1.0 / r;
        for (int u = solid.u0; u <= u1; ++u) {
          const auto k = static_cast<std::size_t>(u);
          const double a = column_[k];
          const V3 d{base[0] + a * step[0], base[1] + a * step[1], base[2] + a * step[2]};
          const double b = e[0] * d[0] + e[1] * d[1] + e[2] * d[2];
          const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
          const double disc = b * b - dd * solid.c;
          if (disc < 0.0) continue;
          const double t = (-b - std::sqrt(disc)) / dd;
          if (t <= 0.0 || t >= rowT_[k]) continue;
          const double nx = (e[0] + t * d[0]) * invR, ny = (e[1] + t * d[1]) * invR, nz = (e[2] + t * d[2]) * invR;
          // Light from above and a little behind the camera: the ball's top is bright, its base dark.
          const double lambert = std::max(0.0, 0.25 * nx + 0.15 * ny + 0.95 * nz);
          rowT_[k] = t;
          rowColour_[k] = colour;
          rowObject_[k] = object;
          rowLight_[k] = static_cast<float>(0.55 + 0.5 * lambert) * lightAt(o[0] + t * d[0], o[1] + t * d[1]);
        }
        break;
      }
      case Solid::Shape::Cylinder: {
        const auto* beacon = solid.beacon >= 0 ? &field_.beacons[static_cast<std::size_t>(solid.beacon)] : nullptr;
        const double white = field_.beaconWhiteHeight, band = field_.beaconBandHeight;
        for (int u = solid.u0; u <= u1; ++u) {
          const auto k = static_cast<std::size_t>(u);
          const double a = column_[k];
          const double dx = base[0] + a * step[0], dy = base[1] + a * step[1], dz = base[2] + a * step[2];
          const double qa = dx * dx + dy * dy;
          if (qa < 1e-12) continue;
          const double b = e[0] * dx + e[1] * dy;
          const double disc = b * b - qa * solid.c;
          if (disc < 0.0) continue;
          const double t = (-b - std::sqrt(disc)) / qa;
          if (t <= 0.0 || t >= rowT_[k]) continue;
          const double z = e[2] + t * dz;
          if (z < 0.0 || z > solid.half[2]) continue;
          SymbolicColor c = SymbolicColor::White;
          if (beacon != nullptr) {
            if (z >= white + band)
              c = beacon->top;
            else if (z >= white)
              c = beacon->bottom;
          }
          rowT_[k] = t;
          rowColour_[k] = static_cast<std::uint8_t>(c);
          rowObject_[k] = object;
          rowLight_[k] = lightAt(o[0] + t * dx, o[1] + t * dy);
        }
        break;
      }
      case Solid::Shape::Box: {
        // The row's rays in the box's frame (turned by -yaw about z): still base + a * step.
        const double cs = solid.cosYaw, sn = solid.sinYaw;
        const V3 lb{cs * base[0] + sn * base[1], -sn * base[0] + cs * base[1], base[2]};
        const V3 ls{cs * step[0] + sn * step[1], -sn * step[0] + cs * step[1], step[2]};
        for (int u = solid.u0; u <= u1; ++u) {
          const auto k = static_cast<std::size_t>(u);
          const double a = column_[k];
          const V3 ld{lb[0] + a * ls[0], lb[1] + a * ls[1], lb[2] + a * ls[2]};
          double t = 0.0;
          if (!rayBox(e, ld, solid.half, t) || t >= rowT_[k]) continue;
          const double dx = base[0] + a * step[0], dy = base[1] + a * step[1];
          rowT_[k] = t;
          rowColour_[k] = colour;
          rowObject_[k] = object;
          rowLight_[k] = 0.95F * lightAt(o[0] + t * dx, o[1] + t * dy);
        }
        break;
      }
    }
  }
}

void Renderer::render(const Scene& scene, const CameraView& camera, std::uint8_t* yuyv, std::uint8_t* labels,
                      VisibleObjects& visible) {
  buildSolids(scene, camera, visible);
  const int w = std::min<int>(camera.width, static_cast<int>(hal::kMaxCameraWidth)) & ~1;
  const int h = std::min<int>(camera.height, static_cast<int>(hal::kMaxCameraHeight));
  if (w <= 0 || h <= 0) {
    visible.count = 0;
    return;
  }
  const auto rowPixels = static_cast<std::size_t>(w);
  const double fx = focal(camera.width, camera.fovX), fy = focal(camera.height, camera.fovY);
  const double cx = camera.width / 2.0, cy = camera.height / 2.0;
  const V3& o = camera.position;
  const auto& R = camera.rotation;
  // The camera in each solid's frame, once per frame.
  for (int k = 0; k < solidCount_; ++k) {
    Solid& s = solids_[static_cast<std::size_t>(k)];
    const V3 rel{o[0] - s.center[0], o[1] - s.center[1], o[2] - s.center[2]};
    switch (s.shape) {
      case Solid::Shape::Sphere:
        s.eye = rel;
        s.c = rel[0] * rel[0] + rel[1] * rel[1] + rel[2] * rel[2] - s.half[0] * s.half[0];
        break;
      case Solid::Shape::Cylinder:
        s.eye = rel;
        s.c = rel[0] * rel[0] + rel[1] * rel[1] - s.half[0] * s.half[0];
        break;
      case Solid::Shape::Box:
        s.eye = {s.cosYaw * rel[0] + s.sinYaw * rel[1], -s.sinYaw * rel[0] + s.cosYaw * rel[1], rel[2]};
        break;
    }
  }
  // Camera ray of pixel (u, v): R * (1, column_[u], row) with column_[u] = -(u + 0.5 - cx) / fx,
  // row = -(v + 0.5 - cy) / fy, so along a row it is base + column_[u] * step.
  for (int u = 0; u < w; ++u) column_[static_cast<std::size_t>(u)] = -(u + 0.5 - cx) / fx;
  const V3 step{R[1], R[4], R[7]};
  for (int v = 0; v < h; ++v) {
    const double b = -(v + 0.5 - cy) / fy;
    const V3 base{R[0] + b * R[2], R[3] + b * R[5], R[6] + b * R[8]};
    traceRow(o, base, step, v, w);

    std::uint8_t* row = yuyv + static_cast<std::size_t>(v) * rowPixels * 2;
    const std::size_t n = static_cast<std::size_t>(rng_.next() % kNoisePairs);
    shadeRow(rowColour_.data(), rowLight_.data(), noise_.data() + 4 * n, yuvOf_.data(), rowY_.data(), row, w,
             options_.blur);
    if (labels != nullptr) std::memcpy(labels + static_cast<std::size_t>(v) * rowPixels, rowColour_.data(), rowPixels);
    // Pixels per object, counted by runs (an object covers neighbouring pixels), over the part
    // of the row that solids covered.
    for (int u = rowObjectsFrom_; u < rowObjectsTo_;) {
      const int object = rowObject_[static_cast<std::size_t>(u)];
      int end = u + 1;
      while (end < rowObjectsTo_ && rowObject_[static_cast<std::size_t>(end)] == object) ++end;
      if (object >= 0) visible.objects[static_cast<std::size_t>(object)].pixels += end - u;
      u = end;
    }
  }
  // Keep only what is in view, in candidate order.
  int kept = 0;
  for (int i = 0; i < visible.count; ++i)
    if (visible.objects[static_cast<std::size_t>(i)].pixels > 0)
      visible.objects[static_cast<std::size_t>(kept++)] = visible.objects[static_cast<std::size_t>(i)];
  visible.count = kept;
}

}  // namespace trot::sim
