#pragma once
// Motion and observation models of the self-localisation, as free functions so that they can be
// checked against hand-computed cases.
#include <cmath>
#include <numbers>

#include "trot/representations/geometry.hpp"

namespace trot::worldmodel {

inline float wrapAngle(float a) {
  constexpr float kPi = std::numbers::pi_v<float>;
  // The common cases (already wrapped, or one turn off) without fmod.
  if (a >= -kPi && a < kPi) return a;
  if (a >= kPi && a < 3.0F * kPi) return a - 2.0F * kPi;
  if (a < -kPi && a >= -3.0F * kPi) return a + 2.0F * kPi;
  if (!std::isfinite(a)) return 0.0F;
  a = std::fmod(a + std::numbers::pi_v<float>, 2.0F * std::numbers::pi_v<float>);
  if (a < 0.0F) a += 2.0F * std::numbers::pi_v<float>;
  return a - std::numbers::pi_v<float>;
}

// Applies a motion given in the robot frame (odometry delta) to a field pose.
inline Pose2 applyMotion(const Pose2& pose, const Pose2& delta) {
  const float c = std::cos(pose.theta);
  const float s = std::sin(pose.theta);
  return {pose.x + c * delta.x - s * delta.y, pose.y + s * delta.x + c * delta.y, wrapAngle(pose.theta + delta.theta)};
}

// The motion from pose `from` to pose `to`, in the frame of `from` (odometry difference).
inline Pose2 relativeMotion(const Pose2& from, const Pose2& to) {
  const float c = std::cos(from.theta);
  const float s = std::sin(from.theta);
  const float dx = to.x - from.x;
  const float dy = to.y - from.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrapAngle(to.theta - from.theta)};
}

// Where a field point appears from a pose: bearing (rad, left positive) and distance (mm).
inline float expectedBearing(const Pose2& pose, Vec2 target) {
  return wrapAngle(std::atan2(target.y - pose.y, target.x - pose.x) - pose.theta);
}
inline float expectedDistance(const Pose2& pose, Vec2 target) {
  return std::hypot(target.x - pose.x, target.y - pose.y);
}

// A robot-frame point in the field frame.
inline Vec2 toField(const Pose2& pose, Vec2 p) {
  const float c = std::cos(pose.theta);
  const float s = std::sin(pose.theta);
  return {pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y};
}

// Likelihood of one measurement with Gaussian noise, mixed with a uniform floor so that one
// wrong observation lowers a particle's weight but never zeroes the whole set.
inline float gaussianLikelihood(float error, float sigma, float floor) {
  const float z = error / sigma;
  return floor + (1.0F - floor) * std::exp(-0.5F * z * z);
}

// Poses from two landmarks: landmark a seen at bearingA and distance distanceA, landmark b at
// bearingB (bearing only). The robot is on the circle of radius distanceA around a; the heading
// theta puts it at a - distanceA (cos(theta + bearingA), sin(theta + bearingA)), and b must then
// appear at bearingB. The roots in theta of that bearing error are found by a scan over the
// circle and bisection (usually one or two). Writes at most `capacity` poses, returns how many.
inline int posesFromTwoLandmarks(Vec2 a, float bearingA, float distanceA, Vec2 b, float bearingB, Pose2* out,
                                 int capacity) {
  constexpr float kPi = std::numbers::pi_v<float>;
  if (!(distanceA > 0.0F) || !std::isfinite(distanceA) || !std::isfinite(bearingA) || !std::isfinite(bearingB))
    return 0;
  auto position = [&](float theta) {
    return Vec2{a.x - distanceA * std::cos(theta + bearingA), a.y - distanceA * std::sin(theta + bearingA)};
  };
  auto error = [&](float theta) {
    const Vec2 p = position(theta);
    return wrapAngle(std::atan2(b.y - p.y, b.x - p.x) - theta - bearingB);
  };
  constexpr int kSteps = 48;
  int count = 0;
  float t0 = -kPi;
  float e0 = error(t0);
  for (int i = 1; i <= kSteps && count < capacity; ++i) {
    const float t1 = -kPi + 2.0F * kPi * static_cast<float>(i) / static_cast<float>(kSteps);
    const float e1 = error(t1);
    // A sign change of the error, not its jump from +pi to -pi.
    if ((e0 <= 0.0F) != (e1 <= 0.0F) && std::fabs(e0 - e1) < kPi) {
      float lo = t0, hi = t1, elo = e0;
      for (int k = 0; k < 20; ++k) {
        const float mid = 0.5F * (lo + hi);
        const float em = error(mid);
        if ((em <= 0.0F) == (elo <= 0.0F)) {
          lo = mid;
          elo = em;
        } else {
          hi = mid;
        }
      }
      const float theta = 0.5F * (lo + hi);
      const Vec2 p = position(theta);
      // Too close to b, its bearing says nothing.
      if (std::hypot(b.x - p.x, b.y - p.y) > 100.0F) out[count++] = {p.x, p.y, wrapAngle(theta)};
    }
    t0 = t1;
    e0 = e1;
  }
  return count;
}

}  // namespace trot::worldmodel
