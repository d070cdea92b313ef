#include "trot/firmware/module_setup.hpp"

#include "builtin_behavior.hpp"
#include "trot/behaviors/lua_behavior.hpp"
#include "gamecontroller/receiver.hpp"
#include "gamecontroller/return_sender.hpp"
#include "health/health_monitor.hpp"
#include "trot/motion/motion_control.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/motion.hpp"
#include "trot/representations/network.hpp"
#include "trot/vision/image_statistics.hpp"
#include "trot/vision/vision_module.hpp"
#include "trot/firmware/worldmodel/world_modules.hpp"

namespace trot::firmware {
namespace {
hal::TimeNs stageBudget(const Config& config, std::string_view module) {
  const std::string key = "stage." + std::string(module) + ".budget_us";
  return config.schema().find(key) != nullptr ? config.getInt(key) * hal::kNsPerUs : 0;
}

void add(std::vector<ModuleEntry>& modules, const Config& config, std::unique_ptr<Module> module) {
  const hal::TimeNs budget = stageBudget(config, module->name());
  modules.push_back({std::move(module), budget});
}

// behavior.engine picks the behaviour. The Lua host goes last: it reads the world
// representations that the modules before it write.
void addBehavior(std::vector<ModuleEntry>& modules, const ModuleEnvironment& env) {
  if (env.config.getString("behavior.engine") == "builtin") {
    add(modules, env.config, makeBuiltinBehavior(env));
    return;
  }
  if (env.config.getString("behavior.engine") == "chaser") {
    add(modules, env.config, makeChaserBehavior(env));
    return;
  }
  const auto settings = behaviors::luaBehaviorSettings(env.config, env.behaviorsDir, env.seed);
  add(modules, env.config, behaviors::makeLuaBehavior(settings, modules, cognitionInputs()));
}
}  // namespace

Declarations cognitionInputs() {
  Declarations d;
  d.writes<FrameInfo>()
      .writes<CameraImage>()
      .writes<JointAngles>()
      .writes<InertialData>()
      .writes<DistanceData>()
      .writes<ButtonInput>()
      .writes<MotionInfo>()
      .writes<NetworkInbox>()
      .writes<RobotIdentity>();
  return d;
}

Declarations motionInputs() {
  Declarations d;
  d.writes<JointSensorData>().writes<MotionInput>();
  return d;
}

std::vector<ModuleEntry> makeCognitionModules(const ModuleEnvironment& env) {
  std::vector<ModuleEntry> modules;
  add(modules, env.config, vision::makeImageStatistics());
  add(modules, env.config, motion::makeCameraPoseProvider(motion::motionParametersFromConfig(env.config)));
  add(modules, env.config, vision::makeVision(vision::visionParametersFrom(env.config)));
  add(modules, env.config, makeGameControllerReceiver(env));
  worldmodel::addWorldModelModules(modules, env, &add);  // checks what the modules above write
  add(modules, env.config, makeHealthMonitor(env));
  addBehavior(modules, env);
  worldmodel::addTeamSender(modules, env, &add);  // sends what the behaviour wrote
  add(modules, env.config, makeGameControllerReturnSender(env));
  return modules;
}

std::vector<ModuleEntry> makeMotionModules(const ModuleEnvironment& env) {
  std::vector<ModuleEntry> modules;
  add(modules, env.config, motion::makeMotionControl(motion::motionParametersFromConfig(env.config)));
  return modules;
}

}  // namespace trot::firmware
