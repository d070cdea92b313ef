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
#include "match_failures.hpp"
#include "match_localization.hpp"
#include "match_network.hpp"
#include "match_report.hpp"
#include "match_stepper.hpp"
#include "trot/hal/bridge_server.hpp"
#include "trot/firmware/config_schema.hpp"
#include "trot/firmware/runtime.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/motion.hpp"
#include "trot/representations/percepts.hpp"
#include "trot/representations/world.hpp"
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
  std::vector<std::string> failures;  // --failure specs (match_failures.hpp)
  double teamLatencyMs = 0.0;
  int gameControllerPort = protocol::gc::kDataPort;
  int returnPort = protocol::gc::kReturnPort;
  int teamPortBase = 10000;
  // Hardware in the loop: this many robots are firmware processes over the bridge.
  int external = 0;
  std::string listen = "unix:/tmp/trot-bridge.sock";
  int bridgeTimeoutMs = 2000;
  double waitSeconds = 60.0;
  std::string redStrategy = "lua";   // lua: the Lua behaviours; chaser: the built-in trivial chaser
  std::string blueStrategy = "lua";
  int threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));  // for the per-robot phase
};

struct Player {
  std::unique_ptr<sim::SimBackend> backend;
  std::unique_ptr<firmware::Runtime> runtime;  // null: a firmware process over the bridge
  std::string removedReason;                   // set when an external robot left the match
  double removedAt = -1.0;
};

// Self-localisation during play, pooled per team over its in-process robots.
nlohmann::json localizationByTeam(const tools::LocalizationTally& tally, sim::World& world) {
  std::vector<int> red, blue;
  for (int i = 0; i < world.robotCount(); ++i) (world.robot(i).team == sim::Uniform::Red ? red : blue).push_back(i);
  return {{"red", tally.pooledJson(red)}, {"blue", tally.pooledJson(blue)}};
}

// Waits for the external firmware processes. Each says its team number (red 1, blue 2) and
// player; the world index is red 1..N, then blue 1..N.
bool admitExternal(hal::bridge::Server& server, const MatchOptions& o, const sim::Referee& referee, std::string& error) {
  std::cerr << "waiting for " << o.external << " firmware process(es) on " << o.listen << " (start each as: trot-firmware --backend bridge --connect "
            << o.listen << " --team T --player P)" << std::endl;
  const int red = referee.teamNumber(sim::Uniform::Red);
  const int blue = referee.teamNumber(sim::Uniform::Blue);
  return server.admit(
      o.external,
      [&](const protocol::bridge::Hello& hello, std::string& name, std::string& reason) {
        if (hello.team != red && hello.team != blue) {
          reason = "team " + std::to_string(hello.team) + " is not in this match (red " + std::to_string(red) + ", blue " + std::to_string(blue) + ")";
          return -1;
        }
        if (hello.player < 1 || hello.player > o.players) {
          reason = "player " + std::to_string(hello.player) + " is not in this match (1.." + std::to_string(o.players) + ")";
          return -1;
        }
        name = std::string(hello.team == red ? "red " : "blue ") + std::to_string(hello.player);
        return (hello.team == red ? 0 : o.players) + hello.player - 1;
      },
      [&](int slot) {
        protocol::bridge::NetworkPlan plan;
        const int team = slot < o.players ? red : blue;
        plan.bindAddress = tools::MatchNetwork::robotAddress(team, slot % o.players + 1);
        plan.sendAddress = 0x7F000001;
        plan.gameControllerPort = static_cast<std::uint16_t>(o.gameControllerPort);
        plan.returnPort = static_cast<std::uint16_t>(o.returnPort);
        plan.teamPortBase = static_cast<std::uint16_t>(o.teamPortBase);
        return plan;
      },
      error);
}

struct StageClock {
  double simS = 0, motionS = 0, cognitionS = 0, physicsS = 0, refereeS = 0, bridgeS = 0;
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
  // A lockstep match runs on simulated time: the Lua engine's wall-clock backstops (for a loaded
  // robot) would make the result depend on the host's load and on --threads. The instruction
  // budget still bounds every tick. A --set below may put them back.
  config.applyOverride("behavior.lua.tick_wall_us=10000000");
  config.applyOverride("behavior.lua.load_wall_us=60000000");
  for (const auto& s : o.overrides) config.applyOverride(s);
  config.applyOverride("network.gamecontroller_port=" + std::to_string(o.gameControllerPort));
  config.applyOverride("network.return_port=" + std::to_string(o.returnPort));
  config.applyOverride("network.team_port_base=" + std::to_string(o.teamPortBase));
  std::vector<tools::FailureSpec> failures;
  for (const auto& f : o.failures) failures.push_back(tools::parseFailure(f, o.players));
  if (o.gcSilenceAfter >= 0.0) failures.push_back(tools::parseFailure("gc-silence@" + std::to_string(o.gcSilenceAfter), o.players));
  if (o.external > 2 * o.players) throw std::invalid_argument("--external " + std::to_string(o.external) + ": at most " + std::to_string(2 * o.players) + " robots play");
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
  tools::MatchNetworkOptions netOptions;
  netOptions.teamLoss = o.teamLoss;
  netOptions.teamLatencyS = o.teamLatencyMs / 1000.0;
  netOptions.gameControllerPort = static_cast<std::uint16_t>(o.gameControllerPort);
  netOptions.returnPort = static_cast<std::uint16_t>(o.returnPort);
  netOptions.teamPortBase = static_cast<std::uint16_t>(o.teamPortBase);
  tools::MatchNetwork network(referee, netOptions, o.seed);

  hal::bridge::ServerOptions bridgeOptions;
  bridgeOptions.replyTimeoutMs = o.bridgeTimeoutMs;
  bridgeOptions.admitTimeoutMs = static_cast<int>(o.waitSeconds * 1000.0);
  bridgeOptions.motionPeriod = config.getInt("motion.period_ms") * hal::kNsPerMs;
  bridgeOptions.cameraPeriod = config.getInt("cognition.period_ms") * hal::kNsPerMs;
  hal::bridge::Server bridge(bridgeOptions);
  std::vector<bool> external(static_cast<std::size_t>(2 * o.players), false);
  if (o.external > 0) {
    std::string error;
    if (!network.openHub(error) || !bridge.listen(o.listen, error) || !admitExternal(bridge, o, referee, error)) {
      std::cerr << "trot match: " << error << "\n";
      return 2;
    }
    for (int slot : bridge.slots()) external[static_cast<std::size_t>(slot)] = true;
  }

  std::vector<Player> players;
  for (sim::Uniform team : {sim::Uniform::Red, sim::Uniform::Blue}) {
    for (int p = 1; p <= o.players; ++p) {
      double x = 0, y = 0, theta = 0;
      sim::Referee::kickoffPose(referee.kickoffPlan(), team, p, team == sim::Uniform::Red, x, y, theta);
      const int index = world.addRobot(team, p, x, y, theta);
      hal::BackendOptions b;
      b.lockstep = true;
      b.seed = Rng::stream(o.seed, 1000 + static_cast<std::uint64_t>(index)).next();
      b.team = referee.teamNumber(team);
      b.player = p;
      b.motionPeriod = config.getInt("motion.period_ms") * hal::kNsPerMs;
      b.cameraPeriod = config.getInt("cognition.period_ms") * hal::kNsPerMs;
      Player player;
      player.backend = std::make_unique<sim::SimBackend>(b, world, index, &network);
      if (external[static_cast<std::size_t>(index)]) {
        network.addExternal(b.team, p);
        bridge.attach(index, *player.backend);
        players.push_back(std::move(player));
        continue;
      }
      network.addInProcess(b.team, player.backend.get());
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
  // The per-robot phase of each step on a pool of --threads threads. Parallel only on the steps
  // that render and run cognition (every cognition.period_ms / motion.period_ms-th): the others
  // cost microseconds, less than waking the pool.
  std::vector<tools::RobotStepper::Robot> inProcess;
  for (auto& p : players)
    if (p.runtime) inProcess.push_back({p.backend.get(), p.runtime.get()});
  tools::RobotStepper stepper(std::move(inProcess), o.threads);
  tools::LocalizationTally localization(world.robotCount(), o.minutes * 600.0 + 600.0);
  tools::LocalizationSeries localizationSeries((std::filesystem::path(o.out) / "localization.csv").string());
  const auto stepsPerFrame = static_cast<std::uint64_t>(std::max<std::int64_t>(1, config.getInt("cognition.period_ms") / config.getInt("motion.period_ms")));
  const auto wallStart = std::chrono::steady_clock::now();
  const double expected = o.minutes * 60.0 + 2 * (refOptions.initialSeconds + refOptions.readySeconds + refOptions.setSeconds);
  double simTime = 0.0;
  std::uint64_t step = 0;
  const double maxTime = expected * 4.0 + 60.0;  // goals add ready/set phases; never run away
  std::vector<sim::SimBackend*> backends;
  for (auto& p : players) backends.push_back(p.backend.get());
  std::vector<hal::bridge::Departure> departures;
  bool gameControllerSilent = false;
  while (!referee.finished() && simTime < maxTime) {
    if (!failures.empty()) {
      const auto active = tools::applyFailures(failures, simTime, backends);
      network.setTeamLoss(active.teamLoss >= 0.0 ? active.teamLoss : o.teamLoss);
      gameControllerSilent = active.gameControllerSilent;
    }
    auto t0 = std::chrono::steady_clock::now();
    // The firmware processes get their frames first, so they work while the in-process robots run.
    if (o.external > 0) {
      for (auto& p : players)
        if (!p.runtime && p.removedReason.empty()) p.backend->advance();  // nobody renders for a robot that left
      bridge.sendStep();
    }
    stepper.step((step + 1) % stepsPerFrame == 0);
    t0 = std::chrono::steady_clock::now();
    if (o.external > 0) {
      bridge.collectReplies(departures);
      for (auto& d : departures) {
        Player& gone = players[static_cast<std::size_t>(d.slot)];
        if (!gone.removedReason.empty()) continue;
        gone.removedReason = d.reason;
        gone.removedAt = simTime;
        referee.withdraw(d.slot);
        network.remove(d.slot);
        std::cerr << "\n" << d.name << " " << d.reason << " at t=" << simTime << " s (step " << d.step
                  << "); the match goes on without it" << std::endl;
      }
      departures.clear();
      stages.bridgeS += seconds(t0, std::chrono::steady_clock::now());
      t0 = std::chrono::steady_clock::now();
    }
    network.pump(simTime);
    world.step(dt);
    auto t4 = std::chrono::steady_clock::now();
    stages.physicsS += seconds(t0, t4);
    if (referee.step(dt) && !gameControllerSilent) network.broadcastGameController(referee.packet().data(), referee.packet().size());
    stages.refereeS += seconds(t4, std::chrono::steady_clock::now());
    simTime += dt;
    ++step;
    if (referee.state() == protocol::gc::State::Playing) track.addHeat(field, world.ballX(), world.ballY());
    if (step % 20 == 0) {
      for (int i = 0; i < world.robotCount(); ++i) {
        const Player& p = players[static_cast<std::size_t>(i)];
        const sim::SimRobot& r = world.robot(i);
        if (!p.runtime) continue;
        const auto& board = p.runtime->cognition().blackboard();
        const RobotPose& pose = board.get<RobotPose>();
        const bool playing = referee.state() == protocol::gc::State::Playing;
        const bool counted = playing && !r.removed &&
                             localization.add(i, simTime, r.x, r.y, r.theta, pose.pose.x, pose.pose.y, pose.pose.theta);
        const GameState& game = board.get<GameState>();
        const Pose2& odometry = board.get<MotionInfo>().odometry;
        const auto& landmarks = board.get<LandmarkPercepts>();
        const auto& linePoints = board.get<LinePointPercepts>();
        tools::LocalizationRow row{simTime, static_cast<int>(referee.state()), r.x, r.y, r.theta, pose.pose.x, pose.pose.y,
                                   pose.pose.theta, pose.confidence, r.removed, game.penalized, r.fallen,
                                   static_cast<int>(game.state), static_cast<int>(landmarks.landmarks.size()),
                                   static_cast<int>(linePoints.points.size()), 0, 0, odometry.x, odometry.y, odometry.theta,
                                   r.robotContactSteps, counted};
        tools::countBadPercepts(field, r.x, r.y, r.theta, landmarks, linePoints, row.badLandmarks, row.badLinePoints);
        localizationSeries.add(i, row);
      }
    }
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
  if (o.external > 0) bridge.finish(protocol::bridge::ByeReason::Finished, "full time");
  for (auto& p : players)
    if (p.runtime) p.runtime->writeStatsToLog();

  nlohmann::json goals = nlohmann::json::array();
  for (const auto& g : referee.goals())
    goals.push_back({{"team", g.team == sim::Uniform::Red ? "red" : "blue"}, {"time_s", g.timeS}, {"player", g.player}, {"own_goal", g.ownGoal}});
  nlohmann::json penalties = nlohmann::json::array();
  for (const auto& p : referee.penalties())
    penalties.push_back({{"team", p.team == sim::Uniform::Red ? "red" : "blue"}, {"player", p.player},
                         {"penalty", protocol::gc::penaltyName(static_cast<std::uint8_t>(p.penalty))}, {"time_s", p.timeS}});
  nlohmann::json robots = nlohmann::json::array();
  nlohmann::json removed = nlohmann::json::array();
  for (int i = 0; i < world.robotCount(); ++i) {
    const auto& r = world.robot(i);
    Player& player = players[static_cast<std::size_t>(i)];
    int penaltyCount = 0;
    for (const auto& p : referee.penalties()) penaltyCount += p.team == r.team && p.player == r.player;
    nlohmann::json robot = {{"team", r.team == sim::Uniform::Red ? "red" : "blue"},
                            {"player", r.player},
                            {"external", player.runtime == nullptr},
                            {"distance_m", std::round(r.distanceMm) / 1000.0},
                            {"kicks", r.kicks},
                            {"touches", r.touches},
                            {"penalties", penaltyCount},
                            {"frames_rendered", player.backend->framesRendered()},
                            {"final_pose", {std::round(r.x), std::round(r.y), std::round(r.theta * 1000.0) / 1000.0}}};
    if (player.runtime) {
      auto& runtime = *player.runtime;
      const nlohmann::json stats = runtime.statsJson();
      robot["cognition_cycles"] = runtime.cognitionCycles();
      robot["motion_cycles"] = runtime.motionCycles();
      robot["watchdog_trips"] = runtime.watchdogTrips();
      robot["gamecontroller"] = stats.value("gamecontroller", nlohmann::json::object());
      robot["health"] = stats.value("health", nlohmann::json::object());
      robot["localization"] = localization.robotJson(i);
    }
    if (!player.removedReason.empty()) {
      const nlohmann::json gone = {{"team", robot["team"]}, {"player", r.player}, {"time_s", std::round(player.removedAt * 1000.0) / 1000.0},
                                   {"reason", player.removedReason}};
      robot["removed"] = gone;
      removed.push_back(gone);
    }
    robots.push_back(robot);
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
      {"team_messages_lost", network.lost()},
      {"team_messages_delivered", network.delivered()},
      {"external_robots", o.external},
      {"removed", removed},
      {"failures", o.failures},
      {"gamecontroller_returns", referee.returnsAccepted()},
      {"robots", robots},
      {"localization", localizationByTeam(localization, world)},
      // Wall-clock: the one field that differs between runs of the same seed.
      {"realtime_factor", std::round(simTime / wall * 100.0) / 100.0}};
  std::ofstream(std::filesystem::path(o.out) / "summary.json") << summary.dump(2) << "\n";
  double renderS = 0.0;
  for (auto& p : players) renderS += static_cast<double>(p.backend->renderCostNs()) * 1e-9;
  // Robot stages in thread-seconds summed over the robots (with --threads > 1 their sum exceeds
  // robots_wall, the wall-clock time of the per-robot phase); cognition and motion per module
  // from the firmware's own stage timers.
  for (const auto& t : stepper.times()) {
    stages.simS += t.simS;
    stages.motionS += t.motionS;
    stages.cognitionS += t.cognitionS;
  }
  nlohmann::json moduleStages = nlohmann::json::object();
  auto addModules = [&](const Pipeline& pipeline, const std::string& loop) {
    for (const auto& s : pipeline.stages()) {
      const std::string key = loop + "." + s.name;
      moduleStages[key] = moduleStages.value(key, 0.0) + s.duration.meanUs() * static_cast<double>(s.duration.count()) * 1e-6;
    }
  };
  for (auto& p : players)
    if (p.runtime) {
      addModules(p.runtime->cognition().pipeline(), "cognition");
      addModules(p.runtime->motionPipeline(), "motion");
    }
  const nlohmann::json timing = {{"wall_s", wall},
                                 {"sim_s", simTime},
                                 {"realtime_factor", simTime / wall},
                                 {"threads", stepper.threads()},
                                 {"robots_wall_s", stepper.wallS()},
                                 {"module_stages_s", moduleStages},
                                 {"stages_s",
                                  {{"sim_step_and_render", stages.simS},
                                   {"of_which_render", renderS},
                                   {"firmware_motion", stages.motionS},
                                   {"firmware_cognition", stages.cognitionS},
                                   {"physics", stages.physicsS},
                                   {"bridge_wait", stages.bridgeS},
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
  cmd->add_option("--out", o->out, "output folder (summary.json, field.png, heatmap.png, track.csv, localization.csv, red1.log)");
  cmd->add_option("--players", o->players, "players per team")->check(CLI::Range(1, 4));
  cmd->add_option("--team-loss", o->teamLoss, "fraction of team messages dropped")->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--gc-silence-after", o->gcSilenceAfter, "failure injection: stop GameController packets after this many simulated seconds");
  cmd->add_option("--failure", o->failures,
                  "failure injection (repeatable): KIND[=VALUE][:ROBOT][@START[-END]], KIND camera-off, camera-stuck, camera-noisy, "
                  "joint-stuck=JOINT, fall, team-loss=P, gc-silence; ROBOT red1..blue4 or all; times in simulated s");
  cmd->add_option("--team-latency-ms", o->teamLatencyMs, "simulated delay of team messages")->check(CLI::Range(0.0, 10000.0));
  cmd->add_option("--external", o->external, "hardware in the loop: this many robots are trot-firmware processes over the bridge")
      ->check(CLI::Range(0, 8));
  cmd->add_option("--listen", o->listen, "bridge address the external robots connect to (unix:PATH or tcp:127.0.0.1:PORT)");
  cmd->add_option("--bridge-timeout-ms", o->bridgeTimeoutMs, "an external robot silent this long is removed")->check(CLI::Range(10, 600000));
  cmd->add_option("--wait", o->waitSeconds, "seconds to wait for the external robots to connect")->check(CLI::Range(0.1, 3600.0));
  cmd->add_option("--gc-port", o->gameControllerPort, "UDP port of GameController data")->check(CLI::Range(1, 65535));
  cmd->add_option("--return-port", o->returnPort, "UDP port of GameController return data")->check(CLI::Range(1, 65535));
  cmd->add_option("--team-port-base", o->teamPortBase, "team messages use this plus the team number")->check(CLI::Range(1, 65000));
  cmd->add_option("--threads", o->threads, "threads for the per-robot phase of each step (default: the machine's cores)")->check(CLI::Range(1, 64));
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
