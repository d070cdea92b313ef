#include "match_setup.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "trot/util/rng.hpp"

namespace trot::tools {
namespace {

MatchNetworkOptions networkOptionsFor(const MatchOptions& o) {
  MatchNetworkOptions n;
  n.teamLoss = o.teamLoss;
  n.teamLatencyS = o.teamLatencyMs / 1000.0;
  n.gameControllerPort = static_cast<std::uint16_t>(o.gameControllerPort);
  n.returnPort = static_cast<std::uint16_t>(o.returnPort);
  n.teamPortBase = static_cast<std::uint16_t>(o.teamPortBase);
  return n;
}

// The world's robots are the firmware's robot model (motion.robot_file): its camera's image size
// is the size the simulator renders.
sim::WorldOptions worldOptionsFor(const Config& config) {
  sim::WorldOptions w;
  w.robotFile = config.getString("motion.robot_file");
  return w;
}

hal::bridge::ServerOptions bridgeOptionsFor(const Config& config, const MatchOptions& o, const sim::World& world) {
  hal::bridge::ServerOptions b;
  b.cameraWidth = static_cast<std::uint16_t>(world.robotModel().camera.width);
  b.cameraHeight = static_cast<std::uint16_t>(world.robotModel().camera.height);
  b.replyTimeoutMs = o.bridgeTimeoutMs;
  b.admitTimeoutMs = static_cast<int>(o.waitSeconds * 1000.0);
  b.motionPeriod = config.getInt("motion.period_ms") * hal::kNsPerMs;
  b.cameraPeriod = config.getInt("cognition.period_ms") * hal::kNsPerMs;
  return b;
}

// The real game's budget is 1,200 messages for two halves of 10 minutes: a shorter match gets
// its share, so that its teams meet the same rate.
constexpr double kRealGameMessages = 1200.0;
constexpr double kRealGameMinutes = 20.0;

sim::RefereeOptions refereeOptionsFor(const MatchOptions& o) {
  sim::RefereeOptions r;
  r.halfSeconds = o.minutes * 60.0 / 2.0;
  r.messageBudget = static_cast<std::uint16_t>(std::lround(kRealGameMessages * o.minutes / kRealGameMinutes));
  return r;
}

hal::BackendOptions backendOptions(const Match& match, const Config& config, const MatchOptions& o, sim::Uniform team,
                                   int player, int index) {
  hal::BackendOptions b;
  b.lockstep = true;
  b.seed = Rng::stream(o.seed, 1000 + static_cast<std::uint64_t>(index)).next();
  b.team = match.referee.teamNumber(team);
  b.player = player;
  b.motionPeriod = config.getInt("motion.period_ms") * hal::kNsPerMs;
  b.cameraPeriod = config.getInt("cognition.period_ms") * hal::kNsPerMs;
  return b;
}

// Whether robot `index` (red 1 is 0) keeps a cycle log, by --robot-logs.
bool keepsLog(const MatchOptions& o, int index) {
  return o.robotLogs == "all" || (o.robotLogs == "red1" && index == 0);
}

// The whole firmware over the robot's backend; --robot-logs says which robots keep a cycle log.
std::unique_ptr<firmware::Runtime> inProcessFirmware(const Config& teamConfig, sim::SimBackend& backend,
                                                     const hal::BackendOptions& b, int index, const std::string& name,
                                                     const MatchOptions& o, const std::string& behaviors) {
  firmware::RuntimeOptions ro;
  ro.seed = b.seed;
  ro.team = b.team;
  ro.player = b.player;
  ro.behaviorsDir = behaviors;
  if (keepsLog(o, index)) ro.logPath = (std::filesystem::path(o.out) / (name + ".log")).string();
  ro.configDump = teamConfig.dump();
  return std::make_unique<firmware::Runtime>(teamConfig, backend, ro);
}

}  // namespace

MatchConfigs matchConfigs(const ConfigSchema& schema, const MatchOptions& o) {
  Config config(schema);
  config.applyOverride("log.level=warn");
  config.applyOverride("log.image_every=25");
  // A lockstep match runs on simulated time: the Lua engine's wall-clock backstops (for a loaded
  // robot) would make the result depend on the host's load and on --threads. The instruction
  // budget still bounds every tick. A --set below may put them back.
  config.applyOverride("behavior.lua.tick_wall_us=10000000");
  config.applyOverride("behavior.lua.load_wall_us=60000000");
  for (const auto& s : o.overrides) config.applyOverride(s);
  config.applyOverride("network.gamecontroller_port=" + std::to_string(o.gameControllerPort));
  config.applyOverride("network.return_port=" + std::to_string(o.returnPort));
  config.applyOverride("network.team_port_base=" + std::to_string(o.teamPortBase));
  // The robots plan their messages over the halves the referee will play.
  config.applyOverride("gamecontroller.half_s=" + std::to_string(o.minutes * 30.0));
  MatchConfigs configs{config, config, config, config};
  configs.red.applyOverride("behavior.engine=" + o.redStrategy);
  configs.blue.applyOverride("behavior.engine=" + o.blueStrategy);
  configs.stationaryKeeper.applyOverride("behavior.engine=builtin");
  return configs;
}

std::vector<FailureSpec> matchFailures(const MatchOptions& o) {
  std::vector<FailureSpec> failures;
  for (const auto& f : o.failures) failures.push_back(parseFailure(f, o.players));
  if (o.gcSilenceAfter >= 0.0)
    failures.push_back(parseFailure("gc-silence@" + std::to_string(o.gcSilenceAfter), o.players));
  return failures;
}

Match::Match(const FieldModel& f, const Config& config, const MatchOptions& o)
    : field(f),
      world(f, worldOptionsFor(config), o.seed),
      refereeOptions(refereeOptionsFor(o)),
      referee(world, refereeOptions),
      network(referee, networkOptionsFor(o), o.seed),
      bridge(bridgeOptionsFor(config, o, world)),
      external(static_cast<std::size_t>(2 * o.players), false) {}

void addPlayers(Match& match, const MatchConfigs& configs, const MatchOptions& o) {
  for (sim::Uniform team : {sim::Uniform::Red, sim::Uniform::Blue}) {
    const bool red = team == sim::Uniform::Red;
    const std::string& behaviors = red ? o.redBehaviors : o.blueBehaviors;
    for (int p = 1; p <= o.players; ++p) {
      const bool stationary = p == 1 && (red ? o.redStationaryKeeper : o.blueStationaryKeeper);
      const Config& teamConfig = stationary ? configs.stationaryKeeper : red ? configs.red : configs.blue;
      double x = 0, y = 0, theta = 0;
      sim::Referee::kickoffPose(match.referee.kickoffPlan(), match.referee.ownGoalSign(team), p,
                                team == sim::Uniform::Red, x, y, theta);
      const int index = match.world.addRobot(team, p, x, y, theta);
      const hal::BackendOptions b = backendOptions(match, configs.base, o, team, p, index);
      Player player;
      player.backend = std::make_unique<sim::SimBackend>(b, match.world, index, &match.network);
      if (match.external[static_cast<std::size_t>(index)]) {
        match.network.addExternal(b.team, p);
        match.bridge.attach(index, *player.backend);
      } else {
        match.network.addInProcess(b.team, player.backend.get());
        const std::string name = (red ? "red" : "blue") + std::to_string(p);
        player.runtime = inProcessFirmware(teamConfig, *player.backend, b, index, name, o, behaviors);
      }
      match.players.push_back(std::move(player));
    }
  }
}

}  // namespace trot::tools
