// trot match: a full 4-vs-4 match in lockstep. Every robot runs the whole firmware
// (firmware::Runtime) over its own sim backend; one World, one referee acting as GameController.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "command_registry.hpp"
#include "match_report.hpp"
#include "trot/firmware/config_schema.hpp"
#include "trot/firmware/runtime.hpp"
#include "trot/sim/referee.hpp"
#include "trot/sim/sim_backend.hpp"

namespace {
using namespace trot;

struct MatchOptions {
  std::uint64_t seed = 1;
  double minutes = 1.0;
  bool realtime = false;
  std::string out = "match_out";
  double teamLoss = 0.0;
  double gcSilenceAfter = -1.0;  // failure injection: the GameController goes silent (s of sim time)
  int players = 4;
  std::vector<std::string> overrides;
  std::string redStrategy = "lua";   // lua: the Lua behaviours; chaser: the built-in trivial chaser
  std::string blueStrategy = "lua";
};

// Team messages between in-process robots (real bytes, in-memory delivery, seeded loss) and
// return data to the referee.
class MatchRouter final : public sim::PacketRouter {
 public:
  MatchRouter(sim::Referee& referee, double loss, std::uint64_t seed) : referee_(referee), loss_(loss), rng_(Rng::stream(seed, 77)) {}
  void add(sim::SimBackend* backend, int team) {
    backends_.push_back(backend);
    teams_.push_back(team);
  }
  void route(int from, std::uint16_t port, const std::uint8_t* data, std::size_t size) override {
    if (port == protocol::gc::kReturnPort) {
      referee_.receiveReturn(data, size);
      return;
    }
    for (std::size_t i = 0; i < backends_.size(); ++i) {
      if (static_cast<int>(i) == from || port != 10000 + teams_[i]) continue;
      if (loss_ > 0.0 && rng_.chance(loss_)) {
        ++lost_;
        continue;
      }
      backends_[i]->memoryNetwork().deliver(port, data, size);
    }
  }
  void broadcast(const std::uint8_t* data, std::size_t size) {
    for (auto* b : backends_) b->memoryNetwork().deliver(protocol::gc::kDataPort, data, size);
  }
  std::uint64_t lost() const { return lost_; }

 private:
  sim::Referee& referee_;
  double loss_;
  Rng rng_;
  std::vector<sim::SimBackend*> backends_;
  std::vector<int> teams_;
  std::uint64_t lost_ = 0;
};

struct Player {
  std::unique_ptr<sim::SimBackend> backend;
  std::unique_ptr<firmware::Runtime> runtime;
};

struct StageClock {
  double simS = 0, motionS = 0, cognitionS = 0, physicsS = 0, refereeS = 0;
};

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

void progress(double fraction, double t, int red, int blue) {
  if (isatty(STDERR_FILENO) == 0) return;
  const int width = 40;
  const int filled = static_cast<int>(fraction * width);
  std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#') << std::string(static_cast<std::size_t>(width - filled), ' ')
            << "] " << static_cast<int>(fraction * 100) << "%  t=" << static_cast<int>(t) << "s  red " << red << " : " << blue
            << " blue " << std::flush;
}

int runMatch(const MatchOptions& o) {
  const FieldModel field = loadField(defaultFieldPath());
  const ConfigSchema schema = firmware::makeConfigSchema();
  Config config(schema);
  config.applyOverride("log.level=warn");
  spdlog::set_level(spdlog::level::warn);  // eight robots' start-up and exit lines would drown the score
  config.applyOverride("log.image_every=25");
  for (const auto& s : o.overrides) config.applyOverride(s);
  // Each team's behaviour (--red-strategy / --blue-strategy) is its own copy of the config.
  Config redConfig = config;
  Config blueConfig = config;
  redConfig.applyOverride("behavior.engine=" + o.redStrategy);
  blueConfig.applyOverride("behavior.engine=" + o.blueStrategy);
  std::filesystem::create_directories(o.out);

  sim::World world(field, sim::WorldOptions{}, o.seed);
  sim::RefereeOptions refOptions;
  refOptions.halfSeconds = o.minutes * 60.0 / 2.0;
  sim::Referee referee(world, refOptions);
  MatchRouter router(referee, o.teamLoss, o.seed);

  std::vector<Player> players;
  for (sim::Uniform team : {sim::Uniform::Red, sim::Uniform::Blue}) {
    for (int p = 1; p <= o.players; ++p) {
      double x = 0, y = 0, theta = 0;
      sim::Referee::kickoffPose(field, team, p, team == sim::Uniform::Red, x, y, theta);
      const int index = world.addRobot(team, p, x, y, theta);
      hal::BackendOptions b;
      b.lockstep = true;
      b.seed = Rng::stream(o.seed, 1000 + static_cast<std::uint64_t>(index)).next();
      b.team = referee.teamNumber(team);
      b.player = p;
      b.motionPeriod = config.getInt("motion.period_ms") * hal::kNsPerMs;
      b.cameraPeriod = config.getInt("cognition.period_ms") * hal::kNsPerMs;
      Player player;
      player.backend = std::make_unique<sim::SimBackend>(b, world, index, &router);
      router.add(player.backend.get(), b.team);
      firmware::RuntimeOptions ro;
      ro.seed = b.seed;
      ro.team = b.team;
      ro.player = p;
      if (index == 0) ro.logPath = (std::filesystem::path(o.out) / "red1.log").string();
      const Config& teamConfig = team == sim::Uniform::Red ? redConfig : blueConfig;
      ro.configDump = teamConfig.dump();
      player.runtime = std::make_unique<firmware::Runtime>(teamConfig, *player.backend, ro);
      players.push_back(std::move(player));
    }
  }
  // Put everybody where the referee wants them before the first step.
  referee.step(0.0);

  const double dt = static_cast<double>(config.getInt("motion.period_ms")) / 1000.0;
  tools::MatchTrack track;
  track.init(field);
  StageClock stages;
  const auto wallStart = std::chrono::steady_clock::now();
  const double expected = o.minutes * 60.0 + 2 * (refOptions.initialSeconds + refOptions.readySeconds + refOptions.setSeconds);
  double simTime = 0.0;
  std::uint64_t step = 0;
  const double maxTime = expected * 4.0 + 60.0;  // goals add ready/set phases; never run away
  while (!referee.finished() && simTime < maxTime) {
    auto t0 = std::chrono::steady_clock::now();
    for (auto& p : players) {
      p.backend->advance();
      auto t1 = std::chrono::steady_clock::now();
      p.runtime->motionCycle();
      auto t2 = std::chrono::steady_clock::now();
      p.runtime->cognitionCycle();
      auto t3 = std::chrono::steady_clock::now();
      stages.simS += seconds(t0, t1);
      stages.motionS += seconds(t1, t2);
      stages.cognitionS += seconds(t2, t3);
      t0 = t3;
    }
    world.step(dt);
    auto t4 = std::chrono::steady_clock::now();
    stages.physicsS += seconds(t0, t4);
    const bool silent = o.gcSilenceAfter >= 0.0 && simTime >= o.gcSilenceAfter;
    if (referee.step(dt) && !silent) router.broadcast(referee.packet().data(), referee.packet().size());
    stages.refereeS += seconds(t4, std::chrono::steady_clock::now());
    simTime += dt;
    ++step;
    if (referee.state() == protocol::gc::State::Playing) track.addHeat(field, world.ballX(), world.ballY());
    if (step % 20 == 0) {
      tools::TrackSample s;
      s.t = simTime;
      s.ballX = world.ballX();
      s.ballY = world.ballY();
      for (int i = 0; i < world.robotCount(); ++i)
        s.robots[static_cast<std::size_t>(i)] = {world.robot(i).x, world.robot(i).y, world.robot(i).theta};
      track.samples.push_back(s);
    }
    if (step % 200 == 0) progress(std::min(1.0, referee.matchTime() / (o.minutes * 60.0)), referee.matchTime(),
                                  referee.score(sim::Uniform::Red), referee.score(sim::Uniform::Blue));
    if (o.realtime) {
      const double ahead = simTime - seconds(wallStart, std::chrono::steady_clock::now());
      if (ahead > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
    }
  }
  const double wall = seconds(wallStart, std::chrono::steady_clock::now());
  progress(1.0, referee.matchTime(), referee.score(sim::Uniform::Red), referee.score(sim::Uniform::Blue));
  if (isatty(STDERR_FILENO) != 0) std::cerr << "\n";
  for (auto& p : players) p.runtime->writeStatsToLog();

  nlohmann::json goals = nlohmann::json::array();
  for (const auto& g : referee.goals())
    goals.push_back({{"team", g.team == sim::Uniform::Red ? "red" : "blue"}, {"time_s", g.timeS}, {"player", g.player}, {"own_goal", g.ownGoal}});
  nlohmann::json penalties = nlohmann::json::array();
  for (const auto& p : referee.penalties())
    penalties.push_back({{"team", p.team == sim::Uniform::Red ? "red" : "blue"}, {"player", p.player},
                         {"penalty", protocol::gc::penaltyName(static_cast<std::uint8_t>(p.penalty))}, {"time_s", p.timeS}});
  nlohmann::json robots = nlohmann::json::array();
  for (int i = 0; i < world.robotCount(); ++i) {
    const auto& r = world.robot(i);
    auto& runtime = *players[static_cast<std::size_t>(i)].runtime;
    int penaltyCount = 0;
    for (const auto& p : referee.penalties()) penaltyCount += p.team == r.team && p.player == r.player;
    robots.push_back({{"team", r.team == sim::Uniform::Red ? "red" : "blue"},
                      {"player", r.player},
                      {"distance_m", std::round(r.distanceMm) / 1000.0},
                      {"kicks", r.kicks},
                      {"touches", r.touches},
                      {"penalties", penaltyCount},
                      {"cognition_cycles", runtime.cognitionCycles()},
                      {"motion_cycles", runtime.motionCycles()},
                      {"watchdog_trips", runtime.watchdogTrips()},
                      {"gamecontroller", runtime.statsJson().value("gamecontroller", nlohmann::json::object())},
                      {"frames_rendered", players[static_cast<std::size_t>(i)].backend->framesRendered()},
                      {"final_pose", {std::round(r.x), std::round(r.y), std::round(r.theta * 1000.0) / 1000.0}}});
  }
  nlohmann::json summary = {
      {"seed", o.seed},
      {"minutes", o.minutes},
      {"strategies", {{"red", o.redStrategy}, {"blue", o.blueStrategy}}},
      {"score", {{"red", referee.score(sim::Uniform::Red)}, {"blue", referee.score(sim::Uniform::Blue)}}},
      {"goals", goals},
      {"penalties", penalties},
      {"ball_outs", referee.ballOuts()},
      {"sim_time_s", std::round(simTime * 1000.0) / 1000.0},
      {"team_messages_lost", router.lost()},
      {"gamecontroller_returns", referee.returnsAccepted()},
      {"robots", robots},
      // Wall-clock: the one field that differs between runs of the same seed.
      {"realtime_factor", std::round(simTime / wall * 100.0) / 100.0}};
  std::ofstream(std::filesystem::path(o.out) / "summary.json") << summary.dump(2) << "\n";
  double renderS = 0.0;
  for (auto& p : players) renderS += static_cast<double>(p.backend->renderCostNs()) * 1e-9;
  const nlohmann::json timing = {{"wall_s", wall},
                                 {"sim_s", simTime},
                                 {"realtime_factor", simTime / wall},
                                 {"stages_s",
                                  {{"sim_step_and_render", stages.simS},
                                   {"of_which_render", renderS},
                                   {"firmware_motion", stages.motionS},
                                   {"firmware_cognition", stages.cognitionS},
                                   {"physics", stages.physicsS},
                                   {"referee", stages.refereeS}}}};
  std::ofstream(std::filesystem::path(o.out) / "timing.json") << timing.dump(2) << "\n";
  tools::writeFieldPng((std::filesystem::path(o.out) / "field.png").string(), field, track, world);
  tools::writeHeatmapPng((std::filesystem::path(o.out) / "heatmap.png").string(), field, track);
  tools::writeTrackCsv((std::filesystem::path(o.out) / "track.csv").string(), track, world.robotCount());
  std::cout << "final score: red " << referee.score(sim::Uniform::Red) << " : " << referee.score(sim::Uniform::Blue)
            << " blue  (" << simTime << " s simulated in " << wall << " s, " << simTime / wall << "x real time; "
            << o.out << "/summary.json)" << std::endl;
  return 0;
}

void setup(CLI::App& root) {
  auto* cmd = root.add_subcommand("match", "play a 4-vs-4 match in the simulator, every robot running the whole firmware");
  auto o = std::make_shared<MatchOptions>();
  cmd->add_option("--seed", o->seed, "seed of the whole match");
  cmd->add_option("--minutes", o->minutes, "playing time (two halves)")->check(CLI::Range(0.05, 60.0));
  cmd->add_flag("--realtime", o->realtime, "pace the match to the wall clock");
  cmd->add_option("--out", o->out, "output folder (summary.json, field.png, heatmap.png, track.csv, red1.log)");
  cmd->add_option("--players", o->players, "players per team")->check(CLI::Range(1, 4));
  cmd->add_option("--team-loss", o->teamLoss, "fraction of team messages dropped")->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--gc-silence-after", o->gcSilenceAfter, "failure injection: stop GameController packets after this many simulated seconds");
  cmd->add_option("--set", o->overrides, "firmware config override key=value (repeatable)");
  cmd->add_option("--red-strategy", o->redStrategy, "red team's behaviour: lua or chaser (the built-in trivial chaser)")
      ->check(CLI::IsMember({"lua", "chaser"}));
  cmd->add_option("--blue-strategy", o->blueStrategy, "blue team's behaviour: lua or chaser")->check(CLI::IsMember({"lua", "chaser"}));
  cmd->callback([o] {
    try {
      trot::tools::exitCode() = runMatch(*o);
    } catch (const std::exception& e) {
      std::cerr << "trot match: " << e.what() << "\n";
      trot::tools::exitCode() = 2;
    }
  });
}
}  // namespace

TROT_COMMAND("match", setup);
