#pragma once
// Odometry from the legs' measured motion: each step the feet are placed by forward kinematics
// of the measured joint angles, the feet on the carpet (stance) are told from the swing feet by
// their height over the plane of the four feet, and the stance feet's motion in the body frame,
// reversed, is the body's motion over the ground. This is what the legs did, not what the walk
// asked for: the servos' lag and a stride the legs could not reach are in it; slip on the
// carpet is not (nothing in the joints sees it). update() does not allocate.
#include <array>

#include <Eigen/Core>

#include "trot/motion/kinematics.hpp"
#include "trot/representations/geometry.hpp"

namespace trot::motion {

class LegOdometry {
 public:
  // A foot is on the carpet when it is at most this high over the lowest one (after levelling).
  static constexpr double kStanceToleranceMm = 2.0;

  explicit LegOdometry(const RobotModel& model) : model_(model) {}

  // Forget the last feet: the next update() moves nothing (after a fall, a pick-up).
  void reset() { valid_ = false; }
  // The body's motion since the last call, in the body frame of the last call (mm, rad), from
  // the measured joint angles; the accumulated odometry() follows it.
  Pose2 update(const JointArray& measured);
  const Pose2& odometry() const { return odometry_; }
  // Which feet the last update() counted as on the carpet (leg order of kLegs).
  const std::array<bool, hal::kLegCount>& stance() const { return stance_; }

 private:
  const RobotModel& model_;
  std::array<Eigen::Vector3d, hal::kLegCount> feet_{};
  std::array<double, hal::kLegCount> clearance_{};
  std::array<bool, hal::kLegCount> stance_{};
  bool valid_ = false;
  Pose2 odometry_;
};

}  // namespace trot::motion
