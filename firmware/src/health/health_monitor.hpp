#pragma once
#include <memory>

#include "trot/firmware/module_setup.hpp"
#include "trot/framework/parameters.hpp"

namespace trot::firmware {
// The monitor's thresholds (docs/parameters.md#health).
#define TROT_HEALTH_PARAMETERS(P)                                                                          \
  P(param::UInt32, darkY, "health.camera_dark_y", 12, (0, 255), "",                                        \
    "an image whose mean Y is below this counts as dark (camera off or covered)")                          \
  P(param::Int, cameraFrames, "health.camera_frames", 5, (1, 1000), "frames",                              \
    "frames in a row before a camera fault (dark, frozen, noisy) is reported")                             \
  P(param::Int, fallFrames, "health.fall_frames", 5, (1, 1000), "frames",                                  \
    "frames in a row with gravity off the body's up axis before a fall is reported")                       \
  P(param::Float, jointError, "health.joint_error_rad", 0.15, (0.01, 3.0), "rad",                          \
    "a stiff joint whose error to its target, averaged over about a second, stays above this is stuck (a " \
    "walking robot's is about 0.06)")                                                                      \
  P(param::SecondsAsNs, teamSilence, "health.team_silence_s", 15.0, (0.2, 600.0), "s",                     \
    "no teammate heard for this long, after one was, is team silence (teammates send every 4-5 s under the " \
    "message budget)")

struct HealthParameters {
  TROT_PARAMETERS(HealthParameters, TROT_HEALTH_PARAMETERS)
};

// HealthMonitor: finds the robot's own faults from its sensors and writes RobotHealth.
// - camera dark (mean Y under health.camera_dark_y), frozen (the image fingerprint unchanged) or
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
