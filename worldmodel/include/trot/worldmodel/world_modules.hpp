#pragma once
// The world-model modules of the cognition loop (see worldmodel/README.md).
#include <memory>
#include <vector>

#include "trot/framework/config.hpp"
#include "trot/framework/module.hpp"
#include "trot/framework/module_environment.hpp"

namespace trot::worldmodel {

// Declares the worldmodel.* keys of these modules.
void declareWorldModelConfig(ConfigSchema& schema);

std::unique_ptr<Module> makeSelfLocator(const ModuleEnvironment& environment);
std::unique_ptr<Module> makeBallLocator(const ModuleEnvironment& environment);
std::unique_ptr<Module> makeTeamReceiver(const ModuleEnvironment& environment);
std::unique_ptr<Module> makeTeamBallLocator(const ModuleEnvironment& environment);
// Carries the behaviour's TeamMessageFields (role, intention, ...) when a module writes them,
// and "none" in those fields otherwise.
std::unique_ptr<Module> makeTeamSender(const ModuleEnvironment& environment);

// All five, for the cognition loop; the pipeline orders them by what they read and write.
std::vector<std::unique_ptr<Module>> makeWorldModelModules(const ModuleEnvironment& environment);

// Stream ids for Rng::stream(seed, id), one per module.
constexpr std::uint64_t kSelfLocatorStream = 0x5e1f;
constexpr std::uint64_t kBallLocatorStream = 0xba11;

}  // namespace trot::worldmodel
