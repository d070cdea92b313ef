#pragma once
#include <memory>
#include <string>

#include "trot/framework/config.hpp"
#include "trot/framework/module.hpp"
#include "trot/motion/head_control.hpp"
#include "trot/motion/walk_engine.hpp"

namespace trot::motion {

struct MotionControlParameters {
  float maxJointSpeedRadPerS = 3.0F;  // transitions: back to stand after a motion, safe stance
  float stepSeconds = 0.005F;
  std::string robotFile;  // empty: defaultRobotModelPath()
  std::string motionDir;  // empty: defaultMotionDir()
  WalkParameters walk;
  HeadParameters head;
};

// Config keys motion.robot_file, motion.motion_dir, motion.walk.*, motion.head.* (README).
void declareMotionConfig(ConfigSchema& schema);
MotionControlParameters motionParametersFromConfig(const Config& config);

// The motion loop's engine: stand, safe stance, walk, keyframe motions and head control, with
// odometry. Loads the robot model and every motion file here, so a broken file stops start-up
// with an error naming it (RobotModelError / MotionFileError).
std::unique_ptr<Module> makeMotionControl(const MotionControlParameters& parameters);

// Cognition: JointAngles + InertialData -> CameraPose (the camera relative to the ground).
std::unique_ptr<Module> makeCameraPoseProvider(const MotionControlParameters& parameters);

}  // namespace trot::motion
