#pragma once
#include <memory>

#include "trot/firmware/module_setup.hpp"

namespace trot::firmware {
// GameControllerReceiver: turns GameController packets in the NetworkInbox into GameState. It
// obeys only valid version-15 packets that name our team; everything else is dropped and
// counted by reason. After `gamecontroller.timeout_s` of silence it falls back to the chest
// button (press: initial -> playing; in playing: toggle penalised).
std::unique_ptr<Module> makeGameControllerReceiver(const ModuleEnvironment& environment);
}  // namespace trot::firmware
