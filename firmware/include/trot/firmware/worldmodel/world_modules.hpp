#pragma once
// The world-model modules of the cognition loop (see firmware/src/worldmodel/README.md).
#include <memory>

#include "trot/firmware/module_setup.hpp"
#include "trot/framework/config.hpp"
#include "trot/framework/module.hpp"
#include "trot/framework/pipeline.hpp"

namespace trot::worldmodel {

// Declares the worldmodel.* and stage.* keys of these modules.
void declareWorldModelConfig(ConfigSchema& schema);

std::unique_ptr<Module> makeSelfLocator(const firmware::ModuleEnvironment& environment);
std::unique_ptr<Module> makeBallLocator(const firmware::ModuleEnvironment& environment);
std::unique_ptr<Module> makeTeamReceiver(const firmware::ModuleEnvironment& environment);
std::unique_ptr<Module> makeTeamBallLocator(const firmware::ModuleEnvironment& environment);
// With `withBehaviorFields` the message carries the behaviour's TeamMessageFields (role,
// intention, ...); without it (no behaviour writes them) those fields are sent as "none".
std::unique_ptr<Module> makeTeamSender(const firmware::ModuleEnvironment& environment, bool withBehaviorFields);

// The pipeline refuses a module that reads what nobody writes, so the world model joins the loop
// as its inputs appear: the localisers once vision writes the percepts. Call before the
// behaviour is added (the Lua behaviour reads what the modules before it write).
using AddModule = void (*)(std::vector<ModuleEntry>&, const Config&, std::unique_ptr<Module>);
int addWorldModelModules(std::vector<ModuleEntry>& modules, const firmware::ModuleEnvironment& environment, AddModule add);
// The team sender, after the behaviour: it carries TeamMessageFields when a module writes them.
int addTeamSender(std::vector<ModuleEntry>& modules, const firmware::ModuleEnvironment& environment, AddModule add);

// Stream ids for Rng::stream(seed, id), one per module.
constexpr std::uint64_t kSelfLocatorStream = 0x5e1f;
constexpr std::uint64_t kBallLocatorStream = 0xba11;

}  // namespace trot::worldmodel
