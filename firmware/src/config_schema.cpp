#include "trot/firmware/config_schema.hpp"

#include "trot/audio/whistle_module.hpp"
#include "trot/behaviors/lua_behavior.hpp"
#include "trot/motion/motion_control.hpp"
#include "trot/worldmodel/world_modules.hpp"
#include "trot/vision/vision_module.hpp"
#include "health/health_monitor.hpp"

namespace trot::firmware {

ConfigSchema makeConfigSchema() {
  ConfigSchema s;
  s.addInt("cognition.period_ms", 40, 5, 1000, "camera frame period that paces cognition");
  s.addInt("cognition.budget_us", 30000, 100, 1000000, "time budget of one cognition cycle");
  s.addInt("cognition.slip_tolerance_us", 5000, 0, 1000000, "a cycle starting later than this after its frame has slipped");
  s.addInt("motion.period_ms", 5, 1, 100, "joint sensor frame period that paces motion");
  s.addInt("motion.budget_us", 2000, 50, 100000, "time budget of one motion cycle");
  s.addInt("motion.watchdog_ms", 200, 10, 10000, "motion takes a safe stance when no fresh request came for this long");
  s.addInt("motion.slip_tolerance_us", 1000, 0, 100000, "a motion cycle starting later than this after its frame has slipped");
  s.addDouble("motion.max_joint_speed", 3.0, 0.1, 20.0, "rad/s cap on any joint target change");
  s.addInt("log.image_every", 1, 0, 1000, "log every Nth camera frame (0: none)");
  s.addString("log.level", "info", {"trace", "debug", "info", "warn", "error", "off"}, "human log level");
  s.addInt("stage.ImageStatistics.budget_us", 2000, 10, 1000000, "budget of the image statistics stage");
  s.addInt("stage.BuiltinBehavior.budget_us", 1000, 10, 1000000, "budget of the built-in behaviour stage");
  s.addInt("stage.GameControllerReceiver.budget_us", 500, 10, 1000000, "budget of the GameController stage");
  s.addInt("stage.MotionControl.budget_us", 1000, 10, 1000000, "budget of the motion engine stage");
  s.addDouble("behavior.head_scan_period_s", 4.0, 0.5, 60.0, "period of the built-in behaviour's head scan");
  s.addDouble("behavior.head_scan_amplitude", 1.2, 0.0, 1.6, "pan amplitude (rad) of the built-in head scan");
  s.addInt("network.gamecontroller_port", 3838, 1, 65535, "UDP port of GameController data");
  s.addInt("network.return_port", 3939, 1, 65535, "UDP port of GameController return data");
  s.addInt("network.team_port_base", 10000, 1, 65000, "team messages use this plus the team number");
  s.addString("network.bind_address", "127.0.0.1", {},
              "address the GameController and team ports bind to: 0.0.0.0 on a robot network, to hear their broadcasts");
  s.addDouble("gamecontroller.timeout_s", 5.0, 0.1, 600.0, "after this silence the robot falls back to its buttons");
  s.addInt("gamecontroller.return_period_ms", 1000, 40, 60000, "how often return data goes to the GameController");
  s.addDouble("gamecontroller.half_s", 600.0, 1.0, 3600.0, "playing time of a half, s (plans the team messages' budget)");
  s.addString("gamecontroller.side_rule", "packet", {"packet", "colour"},
              "which goal the team defends: packet (our place in teams[], as the SPL GameController keeps it) or colour "
              "(the Four-Legged League's rule: red defends yellow, other colours sky-blue)");
  s.addString("gamecontroller.first_listed_goal", "sky-blue", {"sky-blue", "yellow"},
              "the venue: the goal defended by the team the GameController lists first (its left side); the order "
              "swaps with the ends at half time");
  s.addBool("gamecontroller.start_on_whistle", true, "in Set, play on the referee's whistle before the GameController says Playing");
  s.addDouble("gamecontroller.whistle_confirm_s", 18.0, 1.0, 120.0,
              "a whistle that the GameController has not confirmed with Playing this long after it was not ours: back to Set, s");
  s.addInt("stage.GameControllerReturnSender.budget_us", 200, 10, 1000000, "budget of the GameController return stage");
  s.addString("network.team_address", "127.0.0.1", {},
              "where team messages go: the robot network's broadcast address (SPL: 10.0.255.255); return data goes to the GameController's own address");
  behaviors::declareBehaviorConfig(s);
  motion::declareMotionConfig(s);
  worldmodel::declareWorldModelConfig(s);
  declareHealthConfig(s);
  vision::declareVisionConfig(s);
  audio::declareAudioConfig(s);
  return s;
}

}  // namespace trot::firmware
