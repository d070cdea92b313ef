#pragma once
// Omnidirectional trot: diagonal leg pairs (LF+RH, RF+LH) alternate, each foot following a
// stance line and a lifted swing in the body frame, then the closed-form leg IK. The executed
// velocity follows the request under acceleration limits, and the gait's lift fades in and out,
// so starting, stopping and changing the request never jump a joint. Odometry integrates the
// executed velocity. step() does not allocate.
#include <array>

#include <Eigen/Core>

#include "trot/motion/kinematics.hpp"
#include "trot/representations/geometry.hpp"

namespace trot::motion {

struct WalkParameters {
  float stepPeriodS = 0.50F;         // one full gait cycle: each pair swings once
  float stepHeightMm = 15.0F;        // swing foot lift
  float stanceWidthMm = 25.0F;       // feet this far outside the shoulders
  float stanceHeightMm = 105.0F;     // front shoulders above the feet
  float hindRaiseMm = 8.0F;          // hind shoulders this much higher (nose slightly down)
  float frontOffsetMm = 8.0F;        // front feet ahead of their shoulders
  float hindOffsetMm = -8.0F;        // hind feet relative to their shoulders
  float maxForwardMmPerS = 250.0F;   // |forward|, backwards too
  float maxSidewaysMmPerS = 180.0F;
  float maxTurnRadPerS = 1.6F;
  // The fastest foot bounds a combined request: a swing's peak speed is pi/2 times its foot's
  // ground speed, and the servos must keep up with it.
  float maxFootSpeedMmPerS = 250.0F;
  float maxAccelMmPerS2 = 900.0F;    // per axis
  float maxTurnAccelRadPerS2 = 5.0F;
  float fadeS = 0.15F;               // lift fades in and out over this long
};

class WalkEngine {
 public:
  WalkEngine(const RobotModel& model, const WalkParameters& parameters);

  // Back to standing still, phase and velocity zero (odometry kept).
  void reset();
  // Advances the gait by dt seconds towards `request` (mm/s, mm/s, rad/s; zero to stop) and
  // writes the twelve leg joints of `angles` (head untouched).
  void step(const Pose2& request, float dt, JointArray& angles);

  const Pose2& velocity() const { return velocity_; }
  const Pose2& odometry() const { return odometry_; }
  bool standing() const { return amplitude_ <= 0.0F && velocity_.x == 0.0F && velocity_.y == 0.0F && velocity_.theta == 0.0F; }
  float phase() const { return phase_; }
  int ikFailures() const { return ikFailures_; }
  int clippedSteps() const { return clippedSteps_; }  // foot targets pulled in to be reachable
  // The standing pose's leg joints (head joints zero).
  const JointArray& standPose() const { return standPose_; }
  const WalkParameters& parameters() const { return parameters_; }
  Pose2 clampRequest(const Pose2& request) const;

 private:
  Eigen::Vector3d neutralFoot(Leg leg) const;
  const RobotModel& model_;
  WalkParameters parameters_;
  std::array<Eigen::Vector3d, hal::kLegCount> neutral_;
  // Each foot's horizontal offset from its neutral point: stance feet move with the ground,
  // swing feet travel from where they lifted off to where they will land.
  std::array<Eigen::Vector2d, hal::kLegCount> offset_;
  std::array<Eigen::Vector2d, hal::kLegCount> liftOff_;
  std::array<bool, hal::kLegCount> swinging_{};
  JointArray standPose_{};
  JointArray last_{};
  Pose2 velocity_;
  Pose2 odometry_;
  float phase_ = 0.0F;
  float amplitude_ = 0.0F;
  int ikFailures_ = 0;
  int clippedSteps_ = 0;
};

}  // namespace trot::motion
