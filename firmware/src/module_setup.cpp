#include "trot/firmware/module_setup.hpp"

#include "builtin_behavior.hpp"
#include "trot/audio/whistle_module.hpp"
#include "gamecontroller/receiver.hpp"
#include "gamecontroller/return_sender.hpp"
#include "health/health_monitor.hpp"
#include "trot/behaviors/lua_behavior.hpp"
#include "trot/framework/parameters.hpp"
#include "trot/motion/motion_control.hpp"
#include "trot/representations/audio.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/motion.hpp"
#include "trot/representations/network.hpp"
#include "trot/vision/image_statistics.hpp"
#include "trot/vision/vision_module.hpp"
#include "trot/worldmodel/world_modules.hpp"

namespace trot::firmware {
namespace {
void add(std::vector<ModuleEntry>& modules, const Config& config, std::unique_ptr<Module> module) {
  const hal::TimeNs budget = param::stageBudget(config, module->name());
  modules.push_back({std::move(module), budget});
}

// behavior.engine picks the behaviour.
std::unique_ptr<Module> makeBehavior(const ModuleEnvironment& env) {
  const std::string engine = env.config.getString("behavior.engine");
  if (engine == "builtin") return makeBuiltinBehavior(env);
  if (engine == "chaser") return makeChaserBehavior(env);
  return behaviors::makeLuaBehavior(behaviors::luaBehaviorSettings(env.config, env.behaviorsDir, env.seed));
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
      .writes<AudioData>()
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
  add(modules, env.config, audio::makeWhistleDetector(audio::whistleParamsFrom(env.config)));
  add(modules, env.config, makeGameControllerReceiver(env));
  for (auto& module : worldmodel::makeWorldModelModules(env)) add(modules, env.config, std::move(module));
  add(modules, env.config, makeHealthMonitor(env));
  add(modules, env.config, makeBehavior(env));
  add(modules, env.config, makeGameControllerReturnSender(env));
  return modules;
}

std::vector<ModuleEntry> makeMotionModules(const ModuleEnvironment& env) {
  std::vector<ModuleEntry> modules;
  add(modules, env.config, motion::makeMotionControl(motion::motionParametersFromConfig(env.config)));
  return modules;
}

}  // namespace trot::firmware
