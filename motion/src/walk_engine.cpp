#include "trot/motion/walk_engine.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace trot::motion {
namespace {

float approach(float value, float target, float maxChange) {
  return value + std::clamp(target - value, -maxChange, maxChange);
}

// Pair LF+RH leads, RF+LH follows half a cycle later.
float legPhaseOffset(Leg leg) { return (leg == Leg::LF || leg == Leg::RH) ? 0.0F : 0.5F; }

}  // namespace

WalkEngine::WalkEngine(const RobotModel& model, const WalkParameters& parameters)
    : model_(model), parameters_(parameters) {
  for (Leg leg : kLegs) {
    neutral_[legIndex(leg)] = neutralFoot(leg);
    const IkResult r = legIk(model_, leg, neutral_[legIndex(leg)]);
    if (!r.ok())
      throw RobotModelError(model_.source + ": walk stance: " + describe(model_, leg, neutral_[legIndex(leg)], r) +
                            "; change motion.walk.stance_* keys");
    setLegAngles(leg, r.angles, standPose_);
  }
  last_ = standPose_;
  reset();
}

Eigen::Vector3d WalkEngine::neutralFoot(Leg leg) const {
  const LegSpec& spec = model_.leg(leg);
  const double side = isLeft(leg) ? 1.0 : -1.0;
  const double dx = isFront(leg) ? parameters_.frontOffsetMm : parameters_.hindOffsetMm;
  const double height = parameters_.stanceHeightMm + (isFront(leg) ? 0.0F : parameters_.hindRaiseMm);
  return spec.shoulder + Eigen::Vector3d(dx, side * parameters_.stanceWidthMm, -height);
}

void WalkEngine::reset() {
  velocity_ = {};
  phase_ = 0.0F;
  amplitude_ = 0.0F;
  last_ = standPose_;
  for (std::size_t l = 0; l < hal::kLegCount; ++l) {
    offset_[l].setZero();
    liftOff_[l].setZero();
    swinging_[l] = false;
  }
}

Pose2 WalkEngine::clampRequest(const Pose2& r) const {
  Pose2 out;
  out.x = std::clamp(r.x, -parameters_.maxForwardMmPerS, parameters_.maxForwardMmPerS);
  out.y = std::clamp(r.y, -parameters_.maxSidewaysMmPerS, parameters_.maxSidewaysMmPerS);
  out.theta = std::clamp(r.theta, -parameters_.maxTurnRadPerS, parameters_.maxTurnRadPerS);
  if (!std::isfinite(out.x)) out.x = 0.0F;
  if (!std::isfinite(out.y)) out.y = 0.0F;
  if (!std::isfinite(out.theta)) out.theta = 0.0F;
  double fastest = 0.0;
  for (const Eigen::Vector3d& n : neutral_)
    fastest = std::max(fastest, std::hypot(out.x - out.theta * n.y(), out.y + out.theta * n.x()));
  if (fastest > parameters_.maxFootSpeedMmPerS) {
    const auto scale = static_cast<float>(parameters_.maxFootSpeedMmPerS / fastest);
    out.x *= scale;
    out.y *= scale;
    out.theta *= scale;
  }
  return out;
}

void WalkEngine::step(const Pose2& request, float dt, JointArray& angles) {
  const Pose2 target = clampRequest(request);
  const bool wantsToMove = target.x != 0.0F || target.y != 0.0F || target.theta != 0.0F;
  // Lift fades in before the body speeds up and fades out only once it has stopped.
  const float fadeStep = dt / parameters_.fadeS;
  double displaced = 0.0;
  for (const Eigen::Vector2d& o : offset_) displaced = std::max(displaced, o.norm());
  const bool moving = velocity_.x != 0.0F || velocity_.y != 0.0F || velocity_.theta != 0.0F || displaced > 0.5;
  amplitude_ = std::clamp(amplitude_ + ((wantsToMove || moving) ? fadeStep : -fadeStep), 0.0F, 1.0F);
  const Pose2 allowed = amplitude_ >= 1.0F ? target : Pose2{};
  velocity_.x = approach(velocity_.x, allowed.x, parameters_.maxAccelMmPerS2 * dt);
  velocity_.y = approach(velocity_.y, allowed.y, parameters_.maxAccelMmPerS2 * dt);
  velocity_.theta = approach(velocity_.theta, allowed.theta, parameters_.maxTurnAccelRadPerS2 * dt);

  // Odometry in the starting frame from the executed velocity.
  const float c = std::cos(odometry_.theta);
  const float s = std::sin(odometry_.theta);
  odometry_.x += (c * velocity_.x - s * velocity_.y) * dt;
  odometry_.y += (s * velocity_.x + c * velocity_.y) * dt;
  odometry_.theta += velocity_.theta * dt;
  odometry_.theta = std::remainder(odometry_.theta, 2.0F * std::numbers::pi_v<float>);

  if (amplitude_ > 0.0F) {
    phase_ += dt / parameters_.stepPeriodS;
    phase_ -= std::floor(phase_);
  } else {
    phase_ = 0.0F;
    for (Eigen::Vector2d& o : offset_) o.setZero();  // at most 0.5 mm: the feet are home
  }
  const double halfPeriod = 0.5 * parameters_.stepPeriodS;
  for (Leg leg : kLegs) {
    const std::size_t l = legIndex(leg);
    const Eigen::Vector3d& neutral = neutral_[l];
    // The ground under this foot moves against the body; a stance covers half a cycle.
    const Eigen::Vector2d legVelocity(velocity_.x - velocity_.theta * neutral.y(),
                                      velocity_.y + velocity_.theta * neutral.x());
    float p = phase_ + legPhaseOffset(leg);
    p -= std::floor(p);
    double lift = 0.0;
    if (amplitude_ <= 0.0F || p < 0.5F) {
      swinging_[l] = false;
      offset_[l] -= legVelocity * dt;
    } else {
      if (!swinging_[l]) liftOff_[l] = offset_[l];
      swinging_[l] = true;
      const double u = 2.0 * (p - 0.5);
      const Eigen::Vector2d landing = 0.5 * legVelocity * halfPeriod;
      offset_[l] = liftOff_[l] + (landing - liftOff_[l]) * (0.5 * (1.0 - std::cos(std::numbers::pi * u)));
      lift = amplitude_ * parameters_.stepHeightMm * std::sin(std::numbers::pi * u);
    }
    Eigen::Vector3d foot = neutral + Eigen::Vector3d(offset_[l].x(), offset_[l].y(), lift);
    IkResult r = legIk(model_, leg, foot);
    // Out of reach: pull the foot towards its neutral point until it is reachable, so the leg
    // follows the nearest pose it can take instead of freezing and jumping later.
    for (int shrink = 0; !r.ok() && shrink < 6; ++shrink) {
      foot = neutral + 0.7 * (foot - neutral);
      r = legIk(model_, leg, foot);
    }
    if (r.ok()) {
      setLegAngles(leg, r.angles, last_);
    } else {
      ++ikFailures_;  // keep the leg's last reachable pose
    }
    if (foot != neutral + Eigen::Vector3d(offset_[l].x(), offset_[l].y(), lift)) ++clippedSteps_;
  }
  for (std::size_t j = 3; j < hal::kJointCount; ++j) angles[j] = last_[j];
}

}  // namespace trot::motion
