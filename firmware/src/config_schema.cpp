#include "trot/firmware/config_schema.hpp"

#include "health/health_monitor.hpp"
#include "trot/audio/whistle_module.hpp"
#include "trot/behaviors/lua_behavior.hpp"
#include "trot/framework/parameters.hpp"
#include "trot/motion/motion_control.hpp"
#include "trot/vision/vision_module.hpp"
#include "trot/worldmodel/world_modules.hpp"

namespace trot::firmware {
namespace {

// The keys that belong to no module's parameter struct: the loops, the log, the network, the
// GameController link and the built-in behaviour. They are read by name where they are used.
void declareRuntimeConfig(ConfigSchema& s) {
  using param::Bool, param::Double, param::Int, param::Text, param::range;
  param::declare<Int>(s, "cognition.period_ms", 40, range(5, 1000), "ms",
                      "camera frame period, which paces the cognition loop");
  param::declare<Int>(s, "cognition.budget_us", 30000, range(100, 1000000), "us", "time budget of one cognition cycle");
  param::declare<Int>(s, "cognition.slip_tolerance_us", 5000, range(0, 1000000), "us",
                      "a cognition cycle that starts later than this after its frame has slipped");
  param::declare<Int>(s, "cognition.liveness_ms", 2000, range(50, 600000), "ms",
                      "real time: a cognition cycle that has not ended after this long is stuck, and the process "
                      "aborts with a message (the liveness watchdog)");
  param::declare<Int>(s, "motion.period_ms", 5, range(1, 100), "ms",
                      "joint sensor frame period, which paces the motion loop and is its step time");
  param::declare<Int>(s, "motion.budget_us", 2000, range(50, 100000), "us", "time budget of one motion cycle");
  param::declare<Int>(s, "motion.watchdog_ms", 200, range(10, 10000), "ms",
                      "motion takes a safe stance when no fresh request came for this long");
  param::declare<Int>(s, "motion.slip_tolerance_us", 1000, range(0, 100000), "us",
                      "a motion cycle that starts later than this after its frame has slipped");
  param::declare<Int>(s, "log.image_every", 1, range(0, 1000), "",
                      "the cycle log (--log) keeps the camera image of every Nth cognition cycle (0: none)");
  param::declare<Text>(s, "log.level", "info", range("trace", "debug", "info", "warn", "error", "off"), "",
                       "level of the human log");
  param::declare<Double>(s, "behavior.head_scan_period_s", 4.0, range(0.5, 60.0), "s",
                         "period of the built-in behaviour's head scan");
  param::declare<Double>(s, "behavior.head_scan_amplitude", 1.2, range(0.0, 1.6), "rad",
                         "pan amplitude of the built-in behaviour's head scan");
  param::declare<Int>(s, "network.gamecontroller_port", 3838, range(1, 65535), "",
                      "UDP port of the GameController's data");
  param::declare<Int>(s, "network.return_port", 3939, range(1, 65535), "",
                      "UDP port that return data goes to, at the GameController's address");
  param::declare<Int>(s, "network.team_port_base", 10000, range(1, 65000), "",
                      "team messages use this UDP port plus the team number");
  param::declare<Int>(s, "network.max_datagrams_per_cycle", 64, range(1, 100000), "",
                      "datagrams one cognition cycle reads at most (a flood waits in the sockets and is counted, "
                      "not read)");
  param::declare<Text>(s, "network.bind_address", "127.0.0.1", range(), "",
                       "address the GameController and team ports bind to: 0.0.0.0 on a robot network, to hear "
                       "their broadcasts");
  param::declare<Text>(s, "network.team_address", "127.0.0.1", range(), "",
                       "where team messages go: the robot network's broadcast address (SPL: 10.0.255.255); return "
                       "data goes to the GameController's own address");
  param::declare<Double>(s, "gamecontroller.timeout_s", 5.0, range(0.1, 600.0), "s",
                         "after this long without GameController data the robot falls back to its buttons");
  param::declare<Int>(s, "gamecontroller.return_period_ms", 1000, range(40, 60000), "ms",
                      "how often return data goes to the GameController");
  param::declare<Double>(s, "gamecontroller.half_s", 600.0, range(1.0, 3600.0), "s",
                         "playing time of a half, over which the team plans its message budget");
  param::declare<Text>(s, "gamecontroller.side_rule", "packet", range("packet", "colour"), "",
                       "which goal the team defends: packet (its place in the GameController's teams[], which the SPL "
                       "GameController swaps at half time with the ends) or colour (the Four-Legged League's rule: red "
                       "defends the yellow goal, other colours the sky-blue one)");
  param::declare<Text>(s, "gamecontroller.first_listed_goal", "sky-blue", range("sky-blue", "yellow"), "",
                       "the venue: the goal that the team the GameController lists first defends (sky-blue at -x, "
                       "yellow at +x)");
  param::declare<Bool>(s, "gamecontroller.start_on_whistle", true, range(), "",
                       "in SET, play on the referee's whistle before the GameController says PLAYING");
  param::declare<Double>(s, "gamecontroller.whistle_confirm_s", 18.0, range(1.0, 120.0), "s",
                         "a whistle the GameController has not confirmed with PLAYING this long after it was not ours: "
                         "back to SET");
}

// Every stage's budget, cognition's stages and then motion's: side by side they show how the
// cycle budgets (cognition.budget_us, motion.budget_us) are shared out.
struct StageBudget {
  const char* module;
  long long defaultUs;
  const char* stage;
};
constexpr StageBudget kStageBudgets[] = {
    {"ImageStatistics", 2000, "image statistics"},
    {"CameraPoseProvider", 200, "camera pose"},
    {"Vision", 8000, "vision"},
    {"WhistleDetector", 1000, "whistle detector"},
    {"GameControllerReceiver", 500, "GameController receiver"},
    {"SelfLocator", 2000, "self-localisation"},
    {"BallLocator", 500, "ball tracking"},
    {"TeamReceiver", 300, "team message receiver"},
    {"TeamBallLocator", 200, "team ball"},
    {"TeamSender", 300, "team message sender"},
    {"HealthMonitor", 300, "health monitor"},
    {"LuaBehavior", 2000, "Lua behaviour"},
    {"BuiltinBehavior", 1000, "built-in behaviour"},
    {"GameControllerReturnSender", 200, "GameController return"},
    {"MotionControl", 1000, "motion engine"},
};

}  // namespace

ConfigSchema makeConfigSchema() {
  ConfigSchema s;
  declareRuntimeConfig(s);
  for (const StageBudget& b : kStageBudgets) param::declareStageBudget(s, b.module, b.defaultUs, b.stage);
  behaviors::declareBehaviorConfig(s);
  motion::declareMotionConfig(s);
  worldmodel::declareWorldModelConfig(s);
  declareHealthConfig(s);
  vision::declareVisionConfig(s);
  audio::declareAudioConfig(s);
  return s;
}

}  // namespace trot::firmware
