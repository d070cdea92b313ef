// trot match: a full 4-vs-4 match in lockstep. Every robot runs the whole firmware
// (firmware::Runtime) over its own sim backend; one World, one referee acting as GameController.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "command_registry.hpp"
#include "match_external.hpp"
#include "match_loop.hpp"
#include "match_options.hpp"
#include "match_report.hpp"
#include "match_setup.hpp"
#include "match_summary.hpp"
#include "match_view.hpp"
#include "trot/evaluation/teams.hpp"
#include "trot/firmware/config_schema.hpp"

namespace {
using namespace trot;
using tools::MatchOptions;

void checkExternalCount(const MatchOptions& o) {
  if (o.external > 2 * o.players)
    throw std::invalid_argument("--external " + std::to_string(o.external) + ": at most " +
                                std::to_string(2 * o.players) + " robots play");
}

// In-process robots only: the firmware processes keep their own.
void writeFirmwareStats(const tools::Match& match) {
  for (const auto& p : match.players)
    if (p.runtime) p.runtime->writeStatsToLog();
}

// "red lua  2 : 1  blue chaser  |  seed 7  |  2 min, 4 a side": the pictures' title; a team
// from another behaviour folder is named by it ("lua:FOLDER").
std::string pictureTitle(const tools::Match& match, const MatchOptions& o) {
  auto team = [](const std::string& strategy, const std::string& behaviors) {
    return behaviors.empty() ? strategy : strategy + ":" + std::filesystem::path(behaviors).filename().string();
  };
  std::ostringstream title;
  title << "red " << team(o.redStrategy, o.redBehaviors) << "  " << match.referee.score(sim::Uniform::Red) << " : "
        << match.referee.score(sim::Uniform::Blue) << "  blue " << team(o.blueStrategy, o.blueBehaviors) << "  |  seed "
        << o.seed << "  |  " << o.minutes << " min, " << o.players << " a side";
  return title.str();
}

void writeOutputs(const tools::Match& match, const tools::MatchLoop& loop, const MatchOptions& o, double stepS) {
  const std::filesystem::path out(o.out);
  const std::string title = pictureTitle(match, o);
  std::ofstream(out / "summary.json") << tools::summaryJson(match, loop, o).dump(2) << "\n";
  std::ofstream(out / "timing.json") << tools::timingJson(match, loop).dump(2) << "\n";
  tools::writeFieldPng((out / "field.png").string(), match.field, loop.track(), match.world, title);
  tools::writeHeatmapPng((out / "heatmap.png").string(), match.field, loop.track(), title, stepS);
  tools::writeTrackCsv((out / "track.csv").string(), loop.track(), match.world.robotCount());
  if (loop.trapAttempts())
    loop.trapAttempts()->writeCsv((out / "trap_attempts.csv").string(), (out / "trap_decisions.csv").string());
}

void printScore(const tools::Match& match, const tools::MatchLoop& loop, const MatchOptions& o) {
  const double simTime = loop.simTime();
  const double wall = loop.wallS();
  std::cout << "final score: red " << match.referee.score(sim::Uniform::Red) << " : "
            << match.referee.score(sim::Uniform::Blue) << " blue  (" << simTime << " s simulated in " << wall << " s, "
            << simTime / wall << "x real time; " << o.out << "/summary.json)" << std::endl;
}

// rev:REV teams extracted under the output folder; a folder made absolute, as the firmware
// is given it.
MatchOptions withBehaviorFolders(MatchOptions o) {
  for (auto [strategy, behaviors] :
       {std::pair{&o.redStrategy, &o.redBehaviors}, std::pair{&o.blueStrategy, &o.blueBehaviors}}) {
    if (behaviors->empty()) continue;
    if (*strategy != "lua")
      throw std::invalid_argument("a behaviour folder is for a Lua team, not '" + *strategy + "'");
    *behaviors = evaluation::behaviorsFolder(*behaviors, o.out);
    if (!std::filesystem::is_directory(*behaviors)) throw std::invalid_argument("no behaviour folder " + *behaviors);
    *behaviors = std::filesystem::absolute(*behaviors).string();
  }
  return o;
}

int runMatch(const MatchOptions& given) {
  std::filesystem::create_directories(given.out);
  const MatchOptions o = withBehaviorFolders(given);
  const FieldModel field = loadField(defaultFieldPath());
  const ConfigSchema schema = firmware::makeConfigSchema();
  spdlog::set_level(spdlog::level::warn);  // eight robots' start-up and exit lines would drown the score
  const tools::MatchConfigs configs = tools::matchConfigs(schema, o);
  const std::vector<tools::FailureSpec> failures = tools::matchFailures(o);
  checkExternalCount(o);

  tools::Match match(field, configs.base, o);
  std::string error;
  if (o.external > 0 && !tools::connectExternal(match, o, error)) {
    std::cerr << "trot match: " << error << "\n";
    return 2;
  }
  tools::addPlayers(match, configs, o);
  match.referee.step(0.0);  // everybody where the referee wants them before the first step

  tools::MatchLoop loop(match, configs.base, failures, o);
  tools::MatchView view(match, configs.base, o);
  loop.observe(&view);
  loop.run();
  view.finish(o.viewHoldS);
  if (o.external > 0) match.bridge.finish(protocol::bridge::ByeReason::Finished, "full time");
  writeFirmwareStats(match);
  writeOutputs(match, loop, o, static_cast<double>(configs.base.getInt("motion.period_ms")) / 1000.0);
  printScore(match, loop, o);
  return 0;
}

void setup(CLI::App& root) {
  auto* cmd =
      root.add_subcommand("match", "play a 4-vs-4 match in the simulator, every robot running the whole firmware");
  auto o = std::make_shared<MatchOptions>();
  cmd->add_option("--seed", o->seed, "seed of the whole match");
  cmd->add_option("--minutes", o->minutes, "playing time (two halves)")->check(CLI::Range(0.05, 60.0));
  cmd->add_flag("--realtime", o->realtime, "pace the match to the wall clock");
  cmd->add_option("--out", o->out,
                  "output folder (summary.json, field.png, heatmap.png, track.csv, localization.csv, red1.log)");
  cmd->add_option("--robot-logs", o->robotLogs,
                  "which in-process robots keep a cycle log in --out: red1, all (for `trot view`'s beliefs and "
                  "cameras; about 10 MB per robot and simulated minute), none")
      ->check(CLI::IsMember({"red1", "all", "none"}));
  cmd->add_option("--players", o->players, "players per team")->check(CLI::Range(1, 4));
  cmd->add_option("--team-loss", o->teamLoss, "fraction of team messages dropped")->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--gc-silence-after", o->gcSilenceAfter,
                  "failure injection: stop GameController packets after this many simulated seconds");
  cmd->add_option("--failure", o->failures,
                  "failure injection (repeatable): KIND[=VALUE][:ROBOT][@START[-END]], KIND camera-off, camera-stuck, "
                  "camera-noisy, "
                  "joint-stuck=JOINT, fall, team-loss=P, gc-silence; ROBOT red1..blue4 or all; times in simulated s");
  cmd->add_option("--team-latency-ms", o->teamLatencyMs, "simulated delay of team messages")
      ->check(CLI::Range(0.0, 10000.0));
  cmd->add_option("--external", o->external,
                  "hardware in the loop: this many robots are trot-firmware processes over the bridge")
      ->check(CLI::Range(0, 8));
  cmd->add_option("--listen", o->listen,
                  "bridge address the external robots connect to (unix:PATH or tcp:127.0.0.1:PORT)");
  cmd->add_option("--bridge-timeout-ms", o->bridgeTimeoutMs, "an external robot silent this long is removed")
      ->check(CLI::Range(10, 600000));
  cmd->add_option("--wait", o->waitSeconds, "seconds to wait for the external robots to connect")
      ->check(CLI::Range(0.1, 3600.0));
  cmd->add_option("--gc-port", o->gameControllerPort, "UDP port of GameController data")->check(CLI::Range(1, 65535));
  cmd->add_option("--return-port", o->returnPort, "UDP port of GameController return data")
      ->check(CLI::Range(1, 65535));
  cmd->add_option("--team-port-base", o->teamPortBase, "team messages use this plus the team number")
      ->check(CLI::Range(1, 65000));
  cmd->add_option("--view", o->view,
                  "serve the live view on HOST:PORT (e.g. 127.0.0.1:8080; port 0: any free one, printed on stderr); "
                  "the page's controls then pace the match");
  cmd->add_option("--view-hold", o->viewHoldS, "keep serving the view this many seconds after full time")
      ->check(CLI::Range(0.0, 86400.0));
  cmd->add_option("--threads", o->threads,
                  "threads for the per-robot phase of each step (default: the machine's cores)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--set", o->overrides, "firmware config override key=value (repeatable)");
  cmd->add_option("--red-strategy", o->redStrategy, "red team's behaviour: lua or chaser (the built-in trivial chaser)")
      ->check(CLI::IsMember({"lua", "chaser"}));
  cmd->add_option("--blue-strategy", o->blueStrategy, "blue team's behaviour: lua or chaser")
      ->check(CLI::IsMember({"lua", "chaser"}));
  cmd->add_option("--red-behaviors", o->redBehaviors,
                  "red Lua team's behaviour folder, or rev:REV for behaviors/lua of a git revision of this repository "
                  "(extracted under --out; default: this checkout's behaviors/lua)");
  cmd->add_option("--blue-behaviors", o->blueBehaviors, "blue Lua team's behaviour folder or rev:REV");
  cmd->add_flag("--red-stationary-keeper", o->redStationaryKeeper, "red player 1 stands still in its goal");
  cmd->add_flag("--blue-stationary-keeper", o->blueStationaryKeeper, "blue player 1 stands still in its goal");
  cmd->callback(trot::tools::reportingErrors("trot match", [o] { trot::tools::exitCode() = runMatch(*o); }));
}
}  // namespace

TROT_COMMAND("match", setup);
