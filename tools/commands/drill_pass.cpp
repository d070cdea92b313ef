// trot drill pass: the passing drill (trot/evaluation/pass_drill.hpp) in the match simulator.
// The receiver is red player 2 with the whole firmware and the receive skill in play; every
// other robot of the match is off the field. Writes drill.json (the passes by result, catches
// per 100), passes.csv, and the receive skill's attempts (trap_attempts.csv, trap_decisions.csv,
// which `trot experiment trap-replay` learns from).
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "match_loop.hpp"
#include "match_options.hpp"
#include "match_setup.hpp"
#include "trot/evaluation/pass_drill.hpp"
#include "trot/firmware/config_schema.hpp"

namespace {
using namespace trot;

struct DrillOptions {
  evaluation::PassDrillOptions drill;
  std::uint64_t seed = 1;
  std::vector<std::string> sets;
  std::string out = "drill_out";
  std::string behaviors;  // the receiver's behaviour folder (empty: this checkout's)
  int threads = 1;
};

constexpr int kReceiver = 1;  // world index of red player 2

class DrillObserver : public tools::StepObserver {
 public:
  DrillObserver(tools::Match& match, tools::MatchLoop& loop, evaluation::PassDrill& drill)
      : match_(match), loop_(loop), drill_(drill) {}
  bool stepped(double simTime, std::uint64_t /*step*/) override {
    if (match_.referee.inPlay()) drill_.step(match_.world, *loop_.trapAttempts(), simTime);
    if (drill_.done()) loop_.stop();
    return false;
  }

 private:
  tools::Match& match_;
  tools::MatchLoop& loop_;
  evaluation::PassDrill& drill_;
};

tools::MatchOptions matchOptions(const DrillOptions& d) {
  tools::MatchOptions o;
  o.seed = d.seed;
  o.players = 2;
  o.out = d.out;
  o.robotLogs = "none";
  if (!d.behaviors.empty()) o.redBehaviors = std::filesystem::absolute(d.behaviors).string();
  o.threads = d.threads;
  // Long enough for every pass at its longest; the drill stops the match when it has them all.
  o.minutes = std::min(60.0, d.drill.passes * (d.drill.settleS + 2.0 * d.drill.timeoutS) / 60.0 * 2.0 + 1.0);
  o.overrides = {"behavior.lua.hot_reload=false"};
  o.overrides.insert(o.overrides.end(), d.sets.begin(), d.sets.end());
  o.overrides.push_back("behavior.trap.in_play=true");
  return o;
}

void writePasses(const std::string& path, const std::vector<evaluation::PassRecord>& passes) {
  std::ofstream out(path);
  out << "pass,launch_s,end_s,distance_mm,speed_mm_s,aim_mm,attempt,result\n";
  for (const auto& p : passes)
    out << p.pass << ',' << p.launchS << ',' << p.endS << ',' << p.distanceMm << ',' << p.speedMmS << ',' << p.aimMm
        << ',' << p.attempt << ',' << evaluation::passResultName(p.result) << '\n';
}

void run(const DrillOptions& d) {
  evaluation::checkPassDrillOptions(d.drill);
  std::filesystem::create_directories(d.out);
  const tools::MatchOptions o = matchOptions(d);
  const FieldModel field = loadField(defaultFieldPath());
  const ConfigSchema schema = firmware::makeConfigSchema();
  spdlog::set_level(spdlog::level::warn);
  const tools::MatchConfigs configs = tools::matchConfigs(schema, o);
  tools::Match match(field, configs.base, o);
  tools::addPlayers(match, configs, o);
  match.referee.step(0.0);
  for (int i = 0; i < match.world.robotCount(); ++i)
    if (i != kReceiver) match.world.setRemoved(i, true);
  const std::vector<tools::FailureSpec> failures;
  tools::MatchLoop loop(match, configs.base, failures, o);
  evaluation::PassDrill drill(d.drill, d.seed, kReceiver);
  DrillObserver observer(match, loop, drill);
  loop.observe(&observer);
  loop.run();
  if (!drill.done())
    throw std::runtime_error("the match ended after " + std::to_string(drill.passes().size()) + " of " +
                             std::to_string(d.drill.passes) + " passes");
  nlohmann::json j = drill.summary();
  j["seed"] = d.seed;
  j["sets"] = d.sets;
  j["sim_time_s"] = std::round(loop.simTime() * 10.0) / 10.0;
  j["wall_s"] = std::round(loop.wallS() * 10.0) / 10.0;
  std::ofstream(d.out + "/drill.json") << j.dump(1) << "\n";
  writePasses(d.out + "/passes.csv", drill.passes());
  loop.trapAttempts()->writeCsv(d.out + "/trap_attempts.csv", d.out + "/trap_decisions.csv");
  std::cout << "seed " << d.seed << ": " << j["caught"] << " of " << j["passes"] << " passes caught ("
            << j["results"].dump() << "), " << j["sim_time_s"] << " s simulated in " << j["wall_s"] << " s\n";
}

void setup(CLI::App& root) {
  auto d = std::make_shared<DrillOptions>();
  auto& group = trot::tools::subcommandGroup(root, "drill", "drills in the match simulator");
  auto* cmd = group.add_subcommand("pass", "pass after pass at one robot that receives them with the trap");
  cmd->add_option("--passes", d->drill.passes, "passes")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", d->seed, "seed of the match and of the passes");
  cmd->add_option("--near", d->drill.nearMm, "nearest passer, mm")->check(CLI::Range(300.0, 4000.0));
  cmd->add_option("--far", d->drill.farMm, "farthest passer, mm")->check(CLI::Range(300.0, 4000.0));
  cmd->add_option("--speed-min", d->drill.speedMinMmS, "slowest pass, mm/s")->check(CLI::Range(100.0, 5000.0));
  cmd->add_option("--speed-max", d->drill.speedMaxMmS, "fastest pass, mm/s")->check(CLI::Range(100.0, 5000.0));
  cmd->add_option("--aim-sigma", d->drill.aimSigmaMm, "the pass's aim beside the chest, one sigma, mm")
      ->check(CLI::Range(0.0, 500.0));
  cmd->add_option("--set", d->sets, "firmware config override KEY=VALUE (repeatable), e.g. behavior.trap.timing=hand");
  cmd->add_option("--behaviors", d->behaviors, "the receiver's behaviour folder (default: this checkout's)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--threads", d->threads, "threads for the robots' phase (results do not depend on them)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--out", d->out, "folder for drill.json, passes.csv, trap_attempts.csv, trap_decisions.csv");
  cmd->callback(trot::tools::reportingErrors("trot drill pass", [d] { run(*d); }));
}

}  // namespace

TROT_COMMAND("drill-pass", setup);
