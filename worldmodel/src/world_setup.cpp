#include "trot/worldmodel/world_modules.hpp"

namespace trot::worldmodel {

std::vector<std::unique_ptr<Module>> makeWorldModelModules(const ModuleEnvironment& environment) {
  std::vector<std::unique_ptr<Module>> modules;
  modules.push_back(makeSelfLocator(environment));
  modules.push_back(makeBallLocator(environment));
  modules.push_back(makeTeamBallLocator(environment));
  modules.push_back(makeTeamReceiver(environment));
  modules.push_back(makeTeamSender(environment));
  return modules;
}

}  // namespace trot::worldmodel
