#include "trot/firmware/worldmodel/world_modules.hpp"
#include "trot/representations/behavior.hpp"
#include "trot/representations/network.hpp"
#include "trot/representations/percepts.hpp"
#include "trot/representations/world.hpp"

namespace trot::worldmodel {
namespace {
template <Representation T>
bool written(const std::vector<ModuleEntry>& modules) {
  for (const auto& entry : modules) {
    Declarations d;
    entry.module->declare(d);
    if (d.writeSet().test(representationId<T>())) return true;
  }
  return false;
}
}  // namespace

int addWorldModelModules(std::vector<ModuleEntry>& modules, const firmware::ModuleEnvironment& env, AddModule add) {
  const std::size_t before = modules.size();
  const bool percepts = written<LandmarkPercepts>(modules) && written<LinePointPercepts>(modules) && written<BallPercept>(modules);
  if (percepts) {
    add(modules, env.config, makeSelfLocator(env));
    add(modules, env.config, makeBallLocator(env));
    add(modules, env.config, makeTeamBallLocator(env));
  }
  if (!written<TeammateStates>(modules)) add(modules, env.config, makeTeamReceiver(env));
  return static_cast<int>(modules.size() - before);
}

int addTeamSender(std::vector<ModuleEntry>& modules, const firmware::ModuleEnvironment& env, AddModule add) {
  if (!written<RobotPose>(modules) || !written<BallModel>(modules) || written<NetworkOutbox>(modules)) return 0;
  add(modules, env.config, makeTeamSender(env, written<TeamMessageFields>(modules)));
  return 1;
}

}  // namespace trot::worldmodel
