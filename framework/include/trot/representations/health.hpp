#pragma once
// What the robot knows about its own faults: sensors that lie, a body on the ground, links that
// went quiet. Written by the health monitor from the sensors alone, so that a behaviour can react
// and the stats report it (PX4's failure injection is tested against exactly this).
#include <cstdint>

#include "trot/framework/fields.hpp"
#include "trot/framework/representation.hpp"
#include "trot/hal/types.hpp"

namespace trot {

enum class CameraHealth : std::uint8_t { Ok = 0, Dark = 1, Frozen = 2, Noisy = 3 };

struct RobotHealth {
  TROT_REPRESENTATION(RobotHealth);
  CameraHealth camera = CameraHealth::Ok;
  bool fallen = false;
  std::uint16_t stuckJoints = 0;  // bit j: joint j does not follow its target
  bool gameControllerSilent = false;
  bool teamSilent = false;       // no teammate heard for health.team_silence_s
  std::uint32_t faultsStarted = 0;  // every fault that began, of any kind
  TROT_FIELDS(camera, fallen, stuckJoints, gameControllerSilent, teamSilent, faultsStarted)
};

}  // namespace trot
