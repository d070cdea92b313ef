#pragma once
// The per-pixel reference renderer: the simulator's scene traced the plain way, one ray per
// pixel through castRay, candidates filtered per pixel, one Rng draw per pixel pair. Kept only as
// a reference: tests/unit/sim/renderer_reference_test.cpp checks that the current renderer draws
// the same labels, and bench/sim measures the speed-up against it in the same run.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "trot/sim/renderer.hpp"

namespace trot::sim::reference {
namespace detail {
using V3 = std::array<double, 3>;

inline V3 rotate(const std::array<double, 9>& r, const V3& v) {
  return {r[0] * v[0] + r[1] * v[1] + r[2] * v[2], r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
          r[6] * v[0] + r[7] * v[1] + r[8] * v[2]};
}
inline V3 rotateBack(const std::array<double, 9>& r, const V3& v) {
  return {r[0] * v[0] + r[3] * v[1] + r[6] * v[2], r[1] * v[0] + r[4] * v[1] + r[7] * v[2],
          r[2] * v[0] + r[5] * v[1] + r[8] * v[2]};
}
inline double focal(int pixels, double fov) { return static_cast<double>(pixels) / 2.0 / std::tan(fov / 2.0); }

inline std::array<double, 3> yuvFromRgb(double r, double g, double b) {
  return {0.299 * r + 0.587 * g + 0.114 * b, 128.0 - 0.169 * r - 0.331 * g + 0.5 * b,
          128.0 + 0.5 * r - 0.419 * g - 0.081 * b};
}
inline std::uint8_t clampByte(double v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0)); }

// Slab test for a ray against an axis-aligned box (in the box's own frame).
inline bool rayBox(const V3& o, const V3& d, const V3& half, double& tHit) {
  double t0 = 0.0;
  double t1 = 1e300;
  for (std::size_t i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (o[i] < -half[i] || o[i] > half[i]) return false;
      continue;
    }
    double a = (-half[i] - o[i]) / d[i];
    double b = (half[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  tHit = t0;
  return t0 > 0.0;
}
}  // namespace detail
using namespace detail;

class ReferenceRenderer {
 public:
  ReferenceRenderer(const FieldModel& field, RenderOptions options, std::uint64_t seed);
  // Fills width*height*2 bytes of YUYV and width*height labels (labels may be null).
  void render(const Scene& scene, const CameraView& camera, std::uint8_t* yuyv, std::uint8_t* labels,
              VisibleObjects& visible);

 private:
  // One solid in the frame's scene: a box turned about z, a vertical cylinder or a sphere.
  struct Solid {
    enum class Shape : std::uint8_t { Box, Cylinder, Sphere } shape = Shape::Box;
    std::array<double, 3> center{};  // box centre, cylinder base centre, sphere centre
    std::array<double, 3> half{};    // box half extents; cylinder radius, -, height; sphere radius
    double cosYaw = 1.0;
    double sinYaw = 0.0;
    SymbolicColor colour = SymbolicColor::White;
    int object = -1;  // index into the frame's visible-object candidates
    int beacon = -1;  // for beacon cylinders: which beacon, for its bands
    int u0 = 0, u1 = 0, v0 = 0, v1 = 0;  // screen rectangle that may contain it
  };
  struct Hit {
    double t = 1e300;
    SymbolicColor colour = SymbolicColor::None;
    double light = 1.0;
    int object = -1;
  };
  void buildSolids(const Scene& scene, const CameraView& camera, VisibleObjects& visible);
  void castRay(const std::array<double, 3>& origin, const std::array<double, 3>& dir, const int* candidates,
               int candidateCount, Hit& hit) const;
  // The carpet precomputed at kGroundCellMm: its colour and the hall lighting, so a ground pixel
  // costs one lookup instead of line tests and trigonometry.
  static constexpr double kGroundCellMm = 10.0;
  void buildGround();
  std::vector<std::uint8_t> groundLabel_;
  std::vector<float> groundLight_;
  int groundW_ = 0;
  int groundH_ = 0;

  FieldModel field_;
  std::vector<LineSegment> lines_;
  RenderOptions options_;
  Rng rng_;
  std::array<std::array<double, 3>, 16> yuvOf_{};  // by SymbolicColor code; 0 = background wall
  std::array<Solid, 64> solids_{};
  int solidCount_ = 0;
  std::array<std::uint8_t, hal::kMaxCameraWidth * 2> rowScratch_{};
  std::array<int, 64> rowCandidates_{};
};

inline ReferenceRenderer::ReferenceRenderer(const FieldModel& field, RenderOptions options, std::uint64_t seed)
    : field_(field), lines_(field.lines()), options_(options), rng_(Rng::stream(seed, 0x52454E44)) {
  auto set = [&](SymbolicColor c, double r, double g, double b) {
    yuvOf_[static_cast<std::size_t>(c)] = yuvFromRgb(r, g, b);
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
}

inline void ReferenceRenderer::buildGround() {
  const double extX = field_.halfLength() + field_.fringeEnd, extY = field_.halfWidth() + field_.fringeSide;
  groundW_ = static_cast<int>(std::ceil(2.0 * extX / kGroundCellMm));
  groundH_ = static_cast<int>(std::ceil(2.0 * extY / kGroundCellMm));
  groundLabel_.resize(static_cast<std::size_t>(groundW_) * static_cast<std::size_t>(groundH_));
  groundLight_.resize(groundLabel_.size());
  const double var = options_.lightingVariation;
  for (int j = 0; j < groundH_; ++j)
    for (int i = 0; i < groundW_; ++i) {
      const double x = -extX + (i + 0.5) * kGroundCellMm, y = -extY + (j + 0.5) * kGroundCellMm;
      const auto at = static_cast<std::size_t>(j) * static_cast<std::size_t>(groundW_) + static_cast<std::size_t>(i);
      groundLabel_[at] = static_cast<std::uint8_t>(carpetColour(field_, lines_, x, y));
      // Hall lighting: brightest over the centre, dimmer towards the corners and the goals.
      groundLight_[at] = static_cast<float>(
          1.0 - var * (0.5 - 0.5 * std::cos(std::numbers::pi * std::clamp(x / extX, -1.0, 1.0)) *
                                 std::cos(0.5 * std::numbers::pi * std::clamp(y / extY, -1.0, 1.0))));
    }
}

inline void ReferenceRenderer::buildSolids(const Scene& scene, const CameraView& camera, VisibleObjects& visible) {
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
    const double hx = s.shape == Solid::Shape::Box ? std::abs(s.half[0] * s.cosYaw) + std::abs(s.half[1] * s.sinYaw) : s.half[0];
    const double hy = s.shape == Solid::Shape::Box ? std::abs(s.half[0] * s.sinYaw) + std::abs(s.half[1] * s.cosYaw) : s.half[0];
    const double z0 = s.shape == Solid::Shape::Cylinder ? s.center[2] : s.center[2] - (s.shape == Solid::Shape::Box ? s.half[2] : s.half[0]);
    const double z1 = s.shape == Solid::Shape::Cylinder ? s.center[2] + s.half[2] : s.center[2] + (s.shape == Solid::Shape::Box ? s.half[2] : s.half[0]);
    double umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
    bool behind = false;
    bool anyInFront = false;
    for (int c = 0; c < 8; ++c) {
      const V3 p{s.center[0] + ((c & 1) ? hx : -hx), s.center[1] + ((c & 2) ? hy : -hy), (c & 4) ? z1 : z0};
      double u = 0.0, v = 0.0;
      if (!project(camera, p, u, v)) {
        behind = true;
        continue;
      }
      anyInFront = true;
      umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
    }
    if (!anyInFront) return;
    if (behind) {
      s.u0 = 0, s.u1 = camera.width - 1, s.v0 = 0, s.v1 = camera.height - 1;
    } else {
      s.u0 = std::max(0, static_cast<int>(std::floor(umin)) - 1);
      s.u1 = std::min(camera.width - 1, static_cast<int>(std::ceil(umax)) + 1);
      s.v0 = std::max(0, static_cast<int>(std::floor(vmin)) - 1);
      s.v1 = std::min(camera.height - 1, static_cast<int>(std::ceil(vmax)) + 1);
      if (s.u0 > s.u1 || s.v0 > s.v1) return;
    }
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
    add(Solid{Solid::Shape::Box, {backX, 0, goal.height / 2.0}, {wall / 2.0, goal.width / 2.0, goal.height / 2.0}, 1, 0, goal.colour, id});
    for (double side : {-1.0, 1.0})
      add(Solid{Solid::Shape::Box, {midX, side * (goal.width / 2.0 + wall / 2.0), goal.height / 2.0},
                {goal.depth / 2.0, wall / 2.0, goal.height / 2.0}, 1, 0, goal.colour, id});
    add(Solid{Solid::Shape::Box, {midX, 0, goal.height - wall / 2.0}, {goal.depth / 2.0, goal.width / 2.0, wall / 2.0}, 1, 0, goal.colour, id});
  }

  for (std::size_t b = 0; b < field_.beacons.size(); ++b) {
    const auto& beacon = field_.beacons[b];
    const int id = candidate(ObjectKind::Beacon, static_cast<int>(b), {beacon.position.x, beacon.position.y, 0.0});
    Solid s{Solid::Shape::Cylinder, {beacon.position.x, beacon.position.y, 0.0},
            {field_.beaconRadius, 0.0, field_.beaconWhiteHeight + 2.0 * field_.beaconBandHeight}, 1, 0, SymbolicColor::White, id};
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
    add(Solid{Solid::Shape::Box, {robot.x + 185.0 * c, robot.y + 185.0 * s, 235.0}, {40.0, 40.0, 40.0}, c, s,
              SymbolicColor::White, id});
  }
}

inline void ReferenceRenderer::castRay(const V3& o, const V3& d, const int* candidates, int count, Hit& hit) const {
  hit = Hit{};
  if (d[2] < 0.0) {
    const double t = -o[2] / d[2];
    const double x = o[0] + t * d[0], y = o[1] + t * d[1];
    hit.t = t;
    const double extX = field_.halfLength() + field_.fringeEnd, extY = field_.halfWidth() + field_.fringeSide;
    // Compare in double before converting: a ray grazing the horizon hits the ground so far away
    // that the cell index would overflow an int.
    const double ci = (x + extX) / kGroundCellMm, cj = (y + extY) / kGroundCellMm;
    if (ci >= 0.0 && cj >= 0.0 && ci < groundW_ && cj < groundH_) {
      const int i = static_cast<int>(ci), j = static_cast<int>(cj);
      const auto at = static_cast<std::size_t>(j) * static_cast<std::size_t>(groundW_) + static_cast<std::size_t>(i);
      hit.colour = static_cast<SymbolicColor>(groundLabel_[at]);
      hit.light = groundLight_[at];
    } else {
      hit.colour = SymbolicColor::None;
      hit.light = 1.0 - options_.lightingVariation;
    }
    hit.object = -1;
  }
  for (int k = 0; k < count; ++k) {
    const Solid& s = solids_[static_cast<std::size_t>(candidates[k])];
    double t = 0.0;
    switch (s.shape) {
      case Solid::Shape::Sphere: {
        const V3 oc{o[0] - s.center[0], o[1] - s.center[1], o[2] - s.center[2]};
        const double b = oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2];
        const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        const double c = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - s.half[0] * s.half[0];
        const double disc = b * b - dd * c;
        if (disc < 0.0) continue;
        t = (-b - std::sqrt(disc)) / dd;
        if (t <= 0.0 || t >= hit.t) continue;
        const V3 n{(oc[0] + t * d[0]) / s.half[0], (oc[1] + t * d[1]) / s.half[0], (oc[2] + t * d[2]) / s.half[0]};
        // Light from above and a little behind the camera: the ball's top is bright, its base dark.
        const double lambert = std::max(0.0, 0.25 * n[0] + 0.15 * n[1] + 0.95 * n[2]);
        hit = Hit{t, s.colour, 0.55 + 0.5 * lambert, s.object};
        break;
      }
      case Solid::Shape::Cylinder: {
        const double ox = o[0] - s.center[0], oy = o[1] - s.center[1];
        const double a = d[0] * d[0] + d[1] * d[1];
        if (a < 1e-12) continue;
        const double b = ox * d[0] + oy * d[1];
        const double c = ox * ox + oy * oy - s.half[0] * s.half[0];
        const double disc = b * b - a * c;
        if (disc < 0.0) continue;
        t = (-b - std::sqrt(disc)) / a;
        if (t <= 0.0 || t >= hit.t) continue;
        const double z = o[2] + t * d[2] - s.center[2];
        if (z < 0.0 || z > s.half[2]) continue;
        SymbolicColor colour = SymbolicColor::White;
        if (s.beacon >= 0) {
          const auto& beacon = field_.beacons[static_cast<std::size_t>(s.beacon)];
          if (z >= field_.beaconWhiteHeight + field_.beaconBandHeight) colour = beacon.top;
          else if (z >= field_.beaconWhiteHeight) colour = beacon.bottom;
        }
        hit = Hit{t, colour, 1.0, s.object};
        break;
      }
      case Solid::Shape::Box: {
        const V3 rel{o[0] - s.center[0], o[1] - s.center[1], o[2] - s.center[2]};
        const V3 lo{s.cosYaw * rel[0] + s.sinYaw * rel[1], -s.sinYaw * rel[0] + s.cosYaw * rel[1], rel[2]};
        const V3 ld{s.cosYaw * d[0] + s.sinYaw * d[1], -s.sinYaw * d[0] + s.cosYaw * d[1], d[2]};
        if (!rayBox(lo, ld, s.half, t) || t >= hit.t) continue;
        hit = Hit{t, s.colour, 0.95, s.object};
        break;
      }
    }
  }
}

inline void ReferenceRenderer::render(const Scene& scene, const CameraView& camera, std::uint8_t* yuyv, std::uint8_t* labels,
                      VisibleObjects& visible) {
  buildSolids(scene, camera, visible);
  const int w = std::min<int>(camera.width, static_cast<int>(hal::kMaxCameraWidth)) & ~1;
  const int h = std::min<int>(camera.height, static_cast<int>(hal::kMaxCameraHeight));
  const double fx = focal(camera.width, camera.fovX), fy = focal(camera.height, camera.fovY);
  const double cx = camera.width / 2.0, cy = camera.height / 2.0;
  std::array<int, 64> rowSolids{};
  for (int v = 0; v < h; ++v) {
    int rowCount = 0;
    for (int k = 0; k < solidCount_; ++k) {
      const Solid& s = solids_[static_cast<std::size_t>(k)];
      if (v >= s.v0 && v <= s.v1) rowSolids[static_cast<std::size_t>(rowCount++)] = k;
    }
    std::uint8_t* row = yuyv + static_cast<std::size_t>(v) * static_cast<std::size_t>(w) * 2;
    for (int u = 0; u < w; u += 2) {
      const std::uint64_t noise = rng_.next();
      std::array<double, 3> sum{};
      for (int half = 0; half < 2; ++half) {
        const int px = u + half;
        int count = 0;
        for (int k = 0; k < rowCount; ++k) {
          const Solid& s = solids_[static_cast<std::size_t>(rowSolids[static_cast<std::size_t>(k)])];
          if (px >= s.u0 && px <= s.u1) rowCandidates_[static_cast<std::size_t>(count++)] = rowSolids[static_cast<std::size_t>(k)];
        }
        const V3 dc{1.0, -(px + 0.5 - cx) / fx, -(v + 0.5 - cy) / fy};
        const V3 d = rotate(camera.rotation, dc);
        Hit hit;
        castRay(camera.position, d, rowCandidates_.data(), count, hit);
        double light = hit.light;
        if (hit.object >= 0 && hit.t < 1e299) {
          // Objects take the hall lighting of the carpet below them.
          const double extX = field_.halfLength() + field_.fringeEnd, extY = field_.halfWidth() + field_.fringeSide;
          const int gi = static_cast<int>(std::clamp((camera.position[0] + hit.t * d[0] + extX) / kGroundCellMm, 0.0,
                                                     static_cast<double>(groundW_ - 1)));
          const int gj = static_cast<int>(std::clamp((camera.position[1] + hit.t * d[1] + extY) / kGroundCellMm, 0.0,
                                                     static_cast<double>(groundH_ - 1)));
          light *= groundLight_[static_cast<std::size_t>(gj) * static_cast<std::size_t>(groundW_) + static_cast<std::size_t>(gi)];
        }
        const auto& yuv = yuvOf_[static_cast<std::size_t>(hit.colour)];
        const double n = (static_cast<double>((noise >> (16 * half)) & 0xFFFF) / 32767.5 - 1.0) * options_.noiseY;
        row[2 * px] = clampByte(yuv[0] * light + n);
        sum[1] += 128.0 + (yuv[1] - 128.0) * std::min(light, 1.0);
        sum[2] += 128.0 + (yuv[2] - 128.0) * std::min(light, 1.0);
        if (labels != nullptr) labels[static_cast<std::size_t>(v) * static_cast<std::size_t>(w) + static_cast<std::size_t>(px)] =
            static_cast<std::uint8_t>(hit.colour);
        if (hit.object >= 0) ++visible.objects[static_cast<std::size_t>(hit.object)].pixels;
      }
      const double nu = (static_cast<double>((noise >> 32) & 0xFFFF) / 32767.5 - 1.0) * options_.noiseUV;
      const double nv = (static_cast<double>((noise >> 48) & 0xFFFF) / 32767.5 - 1.0) * options_.noiseUV;
      row[2 * u + 1] = clampByte(sum[1] / 2.0 + nu);
      row[2 * u + 3] = clampByte(sum[2] / 2.0 + nv);
    }
    if (options_.blur) {
      std::copy(row, row + 2 * w, rowScratch_.begin());
      for (int u = 1; u + 1 < w; ++u) {
        const int l = rowScratch_[static_cast<std::size_t>(2 * (u - 1))];
        const int c = rowScratch_[static_cast<std::size_t>(2 * u)];
        const int r = rowScratch_[static_cast<std::size_t>(2 * (u + 1))];
        row[2 * u] = static_cast<std::uint8_t>((l + 2 * c + r + 2) / 4);
      }
    }
  }
  // Keep only what is in view, in candidate order.
  int kept = 0;
  for (int i = 0; i < visible.count; ++i)
    if (visible.objects[static_cast<std::size_t>(i)].pixels > 0)
      visible.objects[static_cast<std::size_t>(kept++)] = visible.objects[static_cast<std::size_t>(i)];
  visible.count = kept;
}

}  // namespace trot::sim::reference
