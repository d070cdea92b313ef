#include "sim_frames.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "trot/vision/camera_model.hpp"
#include "trot/vision/color_learning.hpp"

namespace trot::tools {
namespace {
constexpr double kPi = std::numbers::pi;

// Whether the ray of pixel position (u, v) (pixel-centre coordinates) meets the ball.
bool rayMeetsBall(const trot::sim::CameraView& c, const std::array<double, 3>& ball, double radius, double u,
                  double v) {
  const double fx = c.width / 2.0 / std::tan(c.fovX / 2.0), fy = c.height / 2.0 / std::tan(c.fovY / 2.0);
  const std::array<double, 3> local{1.0, -(u - c.width / 2.0) / fx, -(v - c.height / 2.0) / fy};
  const auto& r = c.rotation;
  const std::array<double, 3> d{r[0] * local[0] + r[1] * local[1] + r[2] * local[2],
                                r[3] * local[0] + r[4] * local[1] + r[5] * local[2],
                                r[6] * local[0] + r[7] * local[1] + r[8] * local[2]};
  const std::array<double, 3> e{ball[0] - c.position[0], ball[1] - c.position[1], ball[2] - c.position[2]};
  const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double t = (e[0] * d[0] + e[1] * d[1] + e[2] * d[2]) / dd;
  if (t <= 0.0) return false;
  const double px = e[0] - t * d[0], py = e[1] - t * d[1], pz = e[2] - t * d[2];
  return px * px + py * py + pz * pz <= radius * radius;
}

// The silhouette's extent from (u, v) along (du, dv), both ways, by bisection on the edge.
double chord(const trot::sim::CameraView& c, const std::array<double, 3>& ball, double radius, double u, double v,
             double du, double dv) {
  double total = 0.0;
  for (const double sign : {-1.0, 1.0}) {
    double inside = 0.0, outside = 1.0;
    while (rayMeetsBall(c, ball, radius, u + sign * du * outside, v + sign * dv * outside) && outside < 1e4)
      outside *= 2.0;
    for (int i = 0; i < 40; ++i) {
      const double mid = (inside + outside) / 2.0;
      (rayMeetsBall(c, ball, radius, u + sign * du * mid, v + sign * dv * mid) ? inside : outside) = mid;
    }
    total += inside;
  }
  return total;
}
}  // namespace

void randomFrame(Rng& rng, const FieldModel& field, trot::sim::Renderer& renderer, double light, SimFrame& f) {
  const double hx = field.halfLength() - 200.0;
  const double hy = field.halfWidth() - 200.0;
  const double x = rng.uniform(-hx, hx);
  const double y = rng.uniform(-hy, hy);
  f.yaw = rng.uniform(-kPi, kPi);
  f.pitch = rng.uniform(0.0, 30.0) * kPi / 180.0;
  f.light = light;
  const double z = rng.uniform(160.0, 260.0);
  f.view = trot::sim::cameraLookingAt(x, y, z, f.yaw, f.pitch);
  f.scene = trot::sim::Scene{};
  if (rng.chance(0.75)) {
    const double d = rng.uniform(150.0, 3500.0);
    const double a = f.yaw + rng.uniform(-0.6, 0.6);
    const double fx = field.halfLength();
    const double fy = field.halfWidth();
    f.scene.ballX = std::clamp(x + d * std::cos(a), -fx, fx);
    f.scene.ballY = std::clamp(y + d * std::sin(a), -fy, fy);
  } else {
    f.scene.ballX = rng.uniform(-hx, hx);
    f.scene.ballY = rng.uniform(-hy, hy);
  }
  const int robots = static_cast<int>(rng.below(4));
  for (int i = 0; i < robots; ++i) {
    auto& r = f.scene.robots[static_cast<std::size_t>(i)];
    r.present = true;
    r.x = rng.uniform(-hx, hx);
    r.y = rng.uniform(-hy, hy);
    r.theta = rng.uniform(-kPi, kPi);
    r.uniform = rng.chance(0.5) ? trot::sim::Uniform::Red : trot::sim::Uniform::Blue;
  }
  f.yuyv.resize(static_cast<std::size_t>(f.view.width * f.view.height * 2));
  f.labels.resize(static_cast<std::size_t>(f.view.width * f.view.height));
  renderer.render(f.scene, f.view, f.yuyv.data(), f.labels.data(), f.visible);
  if (light != 1.0)
    for (std::size_t i = 0; i < f.yuyv.size(); ++i) {
      const double v = i % 2 == 0 ? f.yuyv[i] * light : 128.0 + (f.yuyv[i] - 128.0) * light;
      f.yuyv[i] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
}

std::vector<std::uint8_t> toYuv(const SimFrame& f) { return vision::yuyvToYuv(f.yuyv.data(), f.labels.size()); }

FrameTruth frameTruth(const SimFrame& f, const FieldModel& field) {
  FrameTruth t;
  const double height = f.view.position[2];
  const double dx = f.scene.ballX - f.view.position[0];
  const double dy = f.scene.ballY - f.view.position[1];
  t.ballDistanceMm = std::hypot(dx, dy);
  for (int k = 0; k < f.visible.count; ++k) {
    const auto& v = f.visible.objects[static_cast<std::size_t>(k)];
    if (v.kind == trot::sim::ObjectKind::Ball) t.ball = &v;
    if (v.kind == trot::sim::ObjectKind::Beacon && v.index >= 0 && v.index < 8) {
      double u0 = 0, v0 = 0, u1 = 0, v1 = 0;
      const auto& b = field.beacons[static_cast<std::size_t>(v.index)];
      const bool base = trot::sim::project(f.view, {b.position.x, b.position.y, 0.0}, u0, v0);
      const bool top = trot::sim::project(
          f.view, {b.position.x, b.position.y, field.beaconWhiteHeight + 2.0 * field.beaconBandHeight}, u1, v1);
      const auto i = static_cast<std::size_t>(v.index);
      t.beaconAnywhere[i] = true;
      t.beaconEligible[i] =
          base && top && u0 >= 2 && u0 < f.view.width - 2 && v1 >= 0 && v0 < f.view.height && v.pixels >= 40;
    }
    if (v.kind == trot::sim::ObjectKind::Goal && v.index >= 0 && v.index < 2) {
      const auto i = static_cast<std::size_t>(v.index);
      t.goalAnywhere[i] = true;
      t.goalEligible[i] = v.pixels >= 150 && v.u >= 0 && v.u < f.view.width && v.v < f.view.height;
    }
  }
  t.ballRadiusPx = trot::vision::CameraIntrinsics{f.view.width, f.view.height}.fx() * field.ballDiameter / 2.0 /
                   std::max(1.0, std::hypot(t.ballDistanceMm, height - field.ballDiameter / 2.0));
  const std::array<double, 3> centre{f.scene.ballX, f.scene.ballY, field.ballDiameter / 2.0};
  double u = 0.0, v = 0.0;
  if (trot::sim::project(f.view, centre, u, v) && rayMeetsBall(f.view, centre, field.ballDiameter / 2.0, u, v))
    t.ballImageDiameterPx = (chord(f.view, centre, field.ballDiameter / 2.0, u, v, 1.0, 0.0) +
                             chord(f.view, centre, field.ballDiameter / 2.0, u, v, 0.0, 1.0)) /
                            2.0;
  const bool inView = t.ball != nullptr && t.ball->pixels > 0;
  t.ballEligible =
      inView && t.ball->pixels >= 0.5 * kPi * t.ballRadiusPx * t.ballRadiusPx && t.ballDistanceMm <= 3000.0;
  return t;
}

bool ballMatches(const FrameTruth& t, double u, double v) {
  return t.ball != nullptr && t.ball->pixels > 0 &&
         std::hypot(u - t.ball->u, v - t.ball->v) <= std::max(3.0, 1.5 * t.ballRadiusPx);
}

}  // namespace trot::tools
