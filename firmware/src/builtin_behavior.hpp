#pragma once
#include <memory>

#include "trot/firmware/module_setup.hpp"

namespace trot::firmware {
// behavior.engine = builtin, and the safe behaviour: stand and scan the head from side to side,
// looking for the ball.
std::unique_ptr<Module> makeBuiltinBehavior(const ModuleEnvironment& environment);
// behavior.engine = chaser: the trivial chaser, the Lua team's opponent in the match figures.
// Goes for the ball it sees and plays the area shot nearest the opponent goal's direction.
std::unique_ptr<Module> makeChaserBehavior(const ModuleEnvironment& environment);
}  // namespace trot::firmware
