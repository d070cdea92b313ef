// trot series: a series of seeded matches between two teams, on this machine or on a Slurm
// cluster, summed up in series.json, series.md and plots (series_run.hpp).
#include <chrono>
#include <iostream>
#include <sstream>

#include "command_registry.hpp"
#include "series_run.hpp"
#include "trot/series/engine.hpp"

namespace {
using namespace trot;

struct SeriesOptions {
  evaluation::SeriesSetup setup;
  int threads = 1;
  std::string out = "series_out";
  tools::EngineChoice engine;
};

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string describe(const SeriesOptions& o) {
  std::vector<std::string> words{"trot",      "series",
                                 "--red",     o.setup.teamA,
                                 "--blue",    o.setup.teamB,
                                 "--matches", std::to_string(o.setup.matches),
                                 "--minutes", number(o.setup.minutes),
                                 "--seed",    std::to_string(o.setup.seed)};
  if (o.setup.alternateColours) words.push_back("--alternate-colours");
  if (o.setup.stationaryKeepers) words.push_back("--stationary-keepers");
  if (o.setup.teamLoss > 0.0) words.insert(words.end(), {"--team-loss", number(o.setup.teamLoss)});
  for (const std::string& s : o.setup.sets) words.insert(words.end(), {"--set", s});
  words.insert(words.end(), {"--out", o.out});
  return tools::commandLine(words);
}

int runSeries(const SeriesOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const tools::SeriesPlan plan = tools::planSeries(o.setup, o.out, o.threads);
  const auto engine = tools::makeEngine(o.engine, plan.out);
  const auto results = tools::runPlans({&plan}, *engine);
  const nlohmann::json s = tools::finishSeries(plan, results[0], describe(o));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  tools::writeRunJson(plan.out, o.engine, wall, results);
  const auto& r = s["results"]["A"];
  std::cout << "A " << o.setup.teamA << " against B " << o.setup.teamB << ": " << r["wins"] << " wins, " << r["draws"]
            << " draws, " << r["losses"] << " losses (" << plan.out.string() << "/series.md)" << std::endl;
  const std::string failures = series::failureReport(results[0]);
  if (failures.empty()) return 0;
  std::cerr << failures;
  return 1;
}

void setup(CLI::App& root) {
  auto* cmd =
      root.add_subcommand("series", "a series of seeded matches between two teams, locally or on a Slurm cluster");
  auto o = std::make_shared<SeriesOptions>();
  o->setup.teamA = "lua";
  o->setup.teamB = "baseline";
  o->setup.matches = 10;
  o->setup.minutes = 10.0;
  const char* teams = "lua (this checkout), chaser, baseline (data/baseline/baseline.yaml), rev:REV or a folder";
  cmd->add_option("--red", o->setup.teamA, std::string("team A, red in the first match: ") + teams);
  cmd->add_option("--blue", o->setup.teamB, "team B (default: the baseline team)");
  cmd->add_option("--matches", o->setup.matches, "matches in the series")->check(CLI::Range(1, 10000));
  cmd->add_option("--minutes", o->setup.minutes, "playing time of each match")->check(CLI::Range(0.05, 60.0));
  cmd->add_option("--seed", o->setup.seed, "seed of the first match; match i has seed + i");
  cmd->add_flag("--alternate-colours", o->setup.alternateColours, "A plays blue in every second match");
  cmd->add_flag("--stationary-keepers", o->setup.stationaryKeepers,
                "both goalkeepers stand still (NUbots' experiments)");
  cmd->add_option("--team-loss", o->setup.teamLoss, "fraction of team messages the simulator drops in every match")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--set", o->setup.sets, "firmware config override KEY=VALUE for every robot (repeatable)");
  cmd->add_option("--threads", o->threads, "threads of each match (its results do not depend on them)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--out", o->out, "output folder (series.json, series.md, plots, matches/NNN)");
  tools::addEngineOptions(*cmd, o->engine);
  cmd->callback(tools::reportingErrors("trot series", [o] { tools::exitCode() = runSeries(*o); }));
}
}  // namespace

TROT_COMMAND("series", setup);
