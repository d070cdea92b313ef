#pragma once
#include <memory>

#include "trot/firmware/module_setup.hpp"

namespace trot::firmware {
// HealthMonitor: finds the robot's own faults from its sensors and writes RobotHealth.
// - camera dark (mean Y under health.camera_dark_y), frozen (the image checksum unchanged) or
//   noisy (most neighbouring pixels differ wildly), each for health.camera_frames frames;
// - fallen: gravity off the body's up axis for health.fall_frames frames;
// - a stuck joint: a stiff joint whose error to its target, averaged over about a second, stays
//   above health.joint_error_rad;
// - GameController silent (GameState fell back to the buttons) and team silent (no teammate
//   heard for health.team_silence_s after one was).
// Each fault's start and end is logged once, counted by kind in the `health` stats, and the
// robot plays on.
std::unique_ptr<Module> makeHealthMonitor(const ModuleEnvironment& environment);
void declareHealthConfig(ConfigSchema& schema);
}  // namespace trot::firmware
