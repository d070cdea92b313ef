#pragma once
#include <memory>
#include <string>

#include "trot/framework/config.hpp"
#include "trot/framework/module.hpp"
#include "trot/motion/head_control.hpp"
#include "trot/motion/walk_engine.hpp"

namespace trot::motion {

// The motion engine's own parameters (docs/parameters.md#motion); the walk's and the head's are
// in WalkParameters and HeadParameters.
#define TROT_MOTION_CONTROL_PARAMETERS(P)                                                                              \
  P(param::Float, maxJointSpeedRadPerS, "motion.max_joint_speed", 3.0, (0.1, 20.0), "rad/s",                           \
    "speed limit of every joint on its way back to standing after a motion and into the safe stance")                  \
  P(param::Text, robotFile, "motion.robot_file", "", (), "",                                                           \
    "robot model file (empty: robots/ers7.yaml in the build's data folder)")                                           \
  P(param::Text, motionDir, "motion.motion_dir", "", (), "",                                                           \
    "folder of the keyframe motion files, *.motion (empty: motions/ in the build's data folder)")                      \
  P(param::Bool, allowNoMotions, "motion.allow_no_motions", false, (), "",                                             \
    "start with a motion folder that holds no motion (degraded: no kicks, `--stats` motion.motions 0); else it stops " \
    "the start")

struct MotionControlParameters {
  TROT_PARAMETERS(MotionControlParameters, TROT_MOTION_CONTROL_PARAMETERS)
  float stepSeconds = 0.005F;  // the motion loop's period (motion.period_ms)
  WalkParameters walk;
  HeadParameters head;
};

// Declares the motion.* keys of the engine, the walk and the head control.
void declareMotionConfig(ConfigSchema& schema);
MotionControlParameters motionParametersFromConfig(const Config& config);

// The motion loop's engine: stand, safe stance, walk, keyframe motions and head control, with
// odometry. Loads the robot model and every motion file here, so a broken file stops start-up
// with an error naming it (RobotModelError / MotionFileError).
std::unique_ptr<Module> makeMotionControl(const MotionControlParameters& parameters);

// Cognition: JointAngles + InertialData -> CameraPose (the camera relative to the ground).
std::unique_ptr<Module> makeCameraPoseProvider(const MotionControlParameters& parameters);

}  // namespace trot::motion
