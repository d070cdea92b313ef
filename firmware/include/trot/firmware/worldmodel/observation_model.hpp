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

}  // namespace trot::worldmodel
