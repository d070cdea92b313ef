#pragma once
#include <memory>

#include "trot/framework/module.hpp"

namespace trot::motion {

struct MotionControlParameters {
  float maxJointSpeedRadPerS = 3.0F;  // limits every change of target so nothing jumps
  float stepSeconds = 0.005F;
};

// The motion loop's engine: takes the request (stand, safe stance, head angles) and produces
// joint targets that move at bounded speed from the current ones.
std::unique_ptr<Module> makeMotionControl(const MotionControlParameters& parameters);

}  // namespace trot::motion
