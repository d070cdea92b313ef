#pragma once
// Omnidirectional trot: diagonal leg pairs (LF+RH, RF+LH) alternate, each foot following a
// stance line and a lifted swing in the body frame, then the closed-form leg IK. The executed
// velocity follows the request under acceleration limits, and the gait's lift fades in and out,
// so starting, stopping and changing the request never jump a joint. Odometry integrates the
// executed velocity. step() does not allocate.
#include <Eigen/Core>
#include <array>

#include "trot/framework/parameters.hpp"
#include "trot/motion/kinematics.hpp"
#include "trot/representations/geometry.hpp"

namespace trot::motion {

// The walk's configurable parameters (docs/parameters.md#motion). A swing's peak speed is pi/2
// times its foot's ground speed, and the servos must keep up with it: so the fastest foot, not
// each axis alone, bounds a combined request.
#define TROT_WALK_PARAMETERS(P)                                                                                       \
  P(param::Float, stepPeriodS, "motion.walk.step_period_s", 0.5, (0.1, 2.0), "s",                                     \
    "one full gait cycle, in which each diagonal leg pair swings once")                                               \
  P(param::Float, stepHeightMm, "motion.walk.step_height_mm", 15.0, (0.0, 50.0), "mm",                                \
    "how high a swinging foot lifts")                                                                                 \
  P(param::Float, stanceWidthMm, "motion.walk.stance_width_mm", 25.0, (-20.0, 50.0), "mm",                            \
    "how far the feet stand outside the shoulders")                                                                   \
  P(param::Float, stanceHeightMm, "motion.walk.stance_height_mm", 105.0, (70.0, 135.0), "mm",                         \
    "height of the front shoulders above the feet")                                                                   \
  P(param::Float, hindRaiseMm, "motion.walk.hind_raise_mm", 8.0, (-20.0, 20.0), "mm",                                 \
    "how much higher the hind shoulders stand than the front ones (positive: nose down)")                             \
  P(param::Float, maxForwardMmPerS, "motion.walk.max_forward", 250.0, (0.0, 500.0), "mm/s",                           \
    "speed limit forwards and backwards")                                                                             \
  P(param::Float, maxSidewaysMmPerS, "motion.walk.max_sideways", 180.0, (0.0, 400.0), "mm/s", "sideways speed limit") \
  P(param::Float, maxTurnRadPerS, "motion.walk.max_turn", 1.6, (0.0, 4.0), "rad/s", "turning speed limit")            \
  P(param::Float, maxFootSpeedMmPerS, "motion.walk.max_foot_speed", 250.0, (50.0, 600.0), "mm/s",                     \
    "a combined request is scaled down so that no foot moves faster than this over the ground")                       \
  P(param::Float, maxAccelMmPerS2, "motion.walk.max_accel", 900.0, (50.0, 5000.0), "mm/s^2",                          \
    "acceleration limit of the forward and the sideways speed")                                                       \
  P(param::Float, maxTurnAccelRadPerS2, "motion.walk.max_turn_accel", 5.0, (0.5, 30.0), "rad/s^2",                    \
    "acceleration limit of the turning speed")                                                                        \
  P(param::Float, fadeS, "motion.walk.fade_s", 0.15, (0.02, 1.0), "s",                                                \
    "the gait's lift fades in as the walk starts and out as it stops, over this long")

struct WalkParameters {
  TROT_PARAMETERS(WalkParameters, TROT_WALK_PARAMETERS)
  float frontOffsetMm = 8.0F;  // front feet ahead of their shoulders
  float hindOffsetMm = -8.0F;  // hind feet relative to their shoulders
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
