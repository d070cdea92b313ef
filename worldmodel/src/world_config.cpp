#include "module_parameters.hpp"
#include "trot/worldmodel/self_localisation.hpp"
#include "trot/worldmodel/world_modules.hpp"

namespace trot::worldmodel {

void declareWorldModelConfig(ConfigSchema& s) {
  param::declare<LocalisationParams>(s);
  param::declare<SelfLocatorParams>(s);
  param::declare<BallLocatorParams>(s);
  param::declare<TeamCommParams>(s);
}

}  // namespace trot::worldmodel
