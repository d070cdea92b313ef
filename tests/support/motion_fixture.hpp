#pragma once
// The robot model and the motion library the firmware ships (data/robots, data/motions), loaded
// once per program: what the motion tests and the motion benchmark run against.
#include "trot/motion/motion_file.hpp"
#include "trot/motion/robot_model.hpp"

namespace trot::testing {

inline const motion::RobotModel& robotModel() {
  static const motion::RobotModel m = motion::loadRobotModel(motion::defaultRobotModelPath());
  return m;
}

inline const motion::MotionLibrary& motionLibrary() {
  static const motion::MotionLibrary l = motion::loadMotionLibrary(motion::defaultMotionDir(), robotModel());
  return l;
}

}  // namespace trot::testing
