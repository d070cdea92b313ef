#pragma once
#include <memory>

#include "trot/firmware/module_setup.hpp"

namespace trot::firmware {
// GameControllerReturnSender: every `gamecontroller.return_period_ms` (robot time) writes one
// return-data packet (version 4, 32 bytes) for the return port into GameControllerReturn: our
// team and player, whether we lie on the ground, our pose and the ball as we believe them.
std::unique_ptr<Module> makeGameControllerReturnSender(const ModuleEnvironment& environment);
}  // namespace trot::firmware
