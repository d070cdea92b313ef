#pragma once
// Which modules make up each loop. The order inside a loop is not written here: the pipeline
// derives it from the modules' declarations.
#include <cstdint>
#include <string>
#include <vector>

#include "trot/framework/config.hpp"
#include "trot/framework/module_environment.hpp"
#include "trot/framework/pipeline.hpp"

namespace trot::firmware {

using trot::ModuleEnvironment;

std::vector<ModuleEntry> makeCognitionModules(const ModuleEnvironment& environment);
std::vector<ModuleEntry> makeMotionModules(const ModuleEnvironment& environment);

// What each loop writes on its blackboard before running its modules.
Declarations cognitionInputs();
Declarations motionInputs();

}  // namespace trot::firmware
