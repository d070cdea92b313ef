#pragma once
// The world-model modules of the cognition loop (see firmware/src/worldmodel/README.md).
#include <memory>

#include "trot/firmware/module_setup.hpp"
#include "trot/framework/config.hpp"
#include "trot/framework/module.hpp"

namespace trot::worldmodel {

// Declares the worldmodel.* and stage.* keys of these modules.
void declareWorldModelConfig(ConfigSchema& schema);

std::unique_ptr<Module> makeSelfLocator(const firmware::ModuleEnvironment& environment);
std::unique_ptr<Module> makeBallLocator(const firmware::ModuleEnvironment& environment);
std::unique_ptr<Module> makeTeamReceiver(const firmware::ModuleEnvironment& environment);
std::unique_ptr<Module> makeTeamSender(const firmware::ModuleEnvironment& environment);
std::unique_ptr<Module> makeTeamBallLocator(const firmware::ModuleEnvironment& environment);

// Stream ids for Rng::stream(seed, id), one per module.
constexpr std::uint64_t kSelfLocatorStream = 0x5e1f;
constexpr std::uint64_t kBallLocatorStream = 0xba11;

}  // namespace trot::worldmodel
