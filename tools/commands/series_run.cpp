#include "series_run.hpp"

#include <unistd.h>

#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "trot/evaluation/series_report.hpp"
#include "trot/evaluation/teams.hpp"
#include "trot/series/local_engine.hpp"
#include "trot/series/progress_bar.hpp"
#include "trot/series/slurm_engine.hpp"

namespace trot::tools {
namespace {
namespace fs = std::filesystem;
using json = nlohmann::json;

std::string revisionOf(const evaluation::Team& team) {
  return team.behaviors.rfind("rev:", 0) == 0 ? team.behaviors.substr(4) : "";
}

std::string matchFolder(int index) {
  std::ostringstream name;
  name << std::setw(3) << std::setfill('0') << index + 1;
  return name.str();
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

void addEngineOptions(CLI::App& cmd, EngineChoice& c) {
  c.jobs = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  cmd.add_option("--engine", c.engine, "where the matches run: local (a process pool) or slurm (one job array)")
      ->check(CLI::IsMember({"local", "slurm"}));
  cmd.add_option("--jobs", c.jobs, "local: matches at a time (default: the machine's cores)")
      ->check(CLI::Range(1, 256));
  cmd.add_option("--partition", c.partition, "slurm: partition (default: TROT_SLURM_PARTITION, else the cluster's)");
  cmd.add_option("--account", c.account, "slurm: account (default: TROT_SLURM_ACCOUNT, else the user's)");
  cmd.add_option("--shared", c.shared,
                 "slurm: a folder every node mounts, for the job files (default: TROT_SLURM_SHARED, else OUT/slurm); "
                 "OUT and this program must be on such a folder too");
  cmd.add_option("--slurm-arg", c.slurmArgs, "slurm: one more sbatch option, e.g. --time=30 (repeatable)");
}

std::unique_ptr<series::Engine> makeEngine(const EngineChoice& c, const fs::path& out) {
  if (c.engine == "local") return std::make_unique<series::LocalEngine>(c.jobs);
  series::SlurmOptions options = series::SlurmOptions::fromEnvironment();
  if (!c.partition.empty()) options.partition = c.partition;
  if (!c.account.empty()) options.account = c.account;
  if (!c.shared.empty()) options.sharedDir = c.shared;
  if (options.sharedDir.empty()) options.sharedDir = fs::absolute(out) / "slurm";
  options.extraArgs.insert(options.extraArgs.end(), c.slurmArgs.begin(), c.slurmArgs.end());
  return std::make_unique<series::SlurmEngine>(options);
}

SeriesPlan planSeries(evaluation::SeriesSetup setup, const fs::path& out, int threads) {
  SeriesPlan plan;
  plan.out = fs::absolute(out).lexically_normal();
  evaluation::Team a = evaluation::parseTeam(setup.teamA), b = evaluation::parseTeam(setup.teamB);
  setup.revisionA = revisionOf(a);
  setup.revisionB = revisionOf(b);
  // A revision is extracted once, into OUT/teams, and plays as that folder in every match.
  const fs::path teams = plan.out / "teams";
  fs::create_directories(teams);
  const std::string aGiven = a.behaviors, bGiven = b.behaviors;
  a.behaviors = evaluation::behaviorsFolder(aGiven, teams);
  b.behaviors = bGiven == aGiven ? a.behaviors : evaluation::behaviorsFolder(bGiven, teams);
  const std::vector<std::string> aRed = evaluation::matchArguments(a, "red", teams);
  const std::vector<std::string> bBlue = evaluation::matchArguments(b, "blue", teams);
  const std::vector<std::string> aBlue = evaluation::matchArguments(a, "blue", teams);
  const std::vector<std::string> bRed = evaluation::matchArguments(b, "red", teams);
  const std::string self = selfPath();
  for (int i = 0; i < setup.matches; ++i) {
    const fs::path dir = plan.out / "matches" / matchFolder(i);
    // No hot reload: nothing edits the team folders while the matches run, and a match should
    // not watch them.
    std::vector<std::string> argv{self,        "match",
                                  "--seed",    std::to_string(setup.seedOf(i)),
                                  "--minutes", number(setup.minutes),
                                  "--threads", std::to_string(threads),
                                  "--out",     dir.string(),
                                  "--set",     "behavior.lua.hot_reload=false"};
    for (const std::string& s : setup.sets) argv.insert(argv.end(), {"--set", s});
    const bool aIsRed = setup.aIsRed(i);
    for (const auto* part : {aIsRed ? &aRed : &bRed, aIsRed ? &bBlue : &aBlue})
      argv.insert(argv.end(), part->begin(), part->end());
    if (setup.stationaryKeepers) argv.insert(argv.end(), {"--red-stationary-keeper", "--blue-stationary-keeper"});
    if (setup.teamLoss > 0.0) argv.insert(argv.end(), {"--team-loss", number(setup.teamLoss)});
    plan.tasks.push_back({argv, dir});
  }
  plan.setup = std::move(setup);
  return plan;
}

std::vector<std::vector<series::TaskResult>> runPlans(const std::vector<const SeriesPlan*>& plans,
                                                      series::Engine& engine) {
  std::vector<series::Task> all;
  for (const SeriesPlan* p : plans) all.insert(all.end(), p->tasks.begin(), p->tasks.end());
  series::ProgressBar bar = series::ProgressBar::forStderr("matches");
  const std::vector<series::TaskResult> results = engine.run(all, bar.observer());
  bar.finish();
  std::vector<std::vector<series::TaskResult>> split;
  std::size_t next = 0;
  for (const SeriesPlan* p : plans) {
    split.emplace_back(results.begin() + static_cast<std::ptrdiff_t>(next),
                       results.begin() + static_cast<std::ptrdiff_t>(next + p->tasks.size()));
    next += p->tasks.size();
  }
  return split;
}

json finishSeries(const SeriesPlan& plan, const std::vector<series::TaskResult>& results, const std::string& command) {
  std::vector<evaluation::MatchOutcome> outcomes;
  for (std::size_t i = 0; i < results.size(); ++i) {
    evaluation::MatchOutcome o;
    o.index = static_cast<int>(i);
    const fs::path summary = results[i].dir / "summary.json";
    o.ok = results[i].ok() && fs::exists(summary);
    if (o.ok) o.summary = json::parse(std::ifstream(summary));
    outcomes.push_back(std::move(o));
  }
  const json s = evaluation::seriesJson(plan.setup, outcomes);
  std::ofstream(plan.out / "series.json") << s.dump(2) << "\n";
  std::ofstream(plan.out / "series.md") << evaluation::seriesMarkdown(s, command);
  std::ofstream(plan.out / "command.txt") << command << "\n";
  evaluation::writeSeriesPlots(s, plan.out);
  return s;
}

void writeRunJson(const fs::path& dir, const EngineChoice& c, double wallSeconds,
                  const std::vector<std::vector<series::TaskResult>>& results) {
  json tasks = json::array();
  for (const auto& group : results)
    for (const series::TaskResult& r : group)
      tasks.push_back({{"dir", r.dir.string()},
                       {"exit_status", r.exitStatus},
                       {"attempts", r.attempts},
                       {"wall_s", r.wallSeconds},
                       {"failure", r.failure}});
  const json run = {{"engine", c.engine},
                    {"jobs", c.engine == "local" ? json(c.jobs) : json(nullptr)},
                    {"wall_s", wallSeconds},
                    {"tasks", tasks}};
  std::ofstream(dir / "run.json") << run.dump(2) << "\n";
}

std::string commandLine(const std::vector<std::string>& words) {
  std::string line;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& arg = words[i];
    const bool plain = !arg.empty() && arg.find_first_not_of(
                                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=:+,") ==
                                           std::string::npos;
    if (i > 0) line += ' ';
    if (plain) {
      line += arg;
    } else {
      line += '\'';
      for (char c : arg) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
      line += '\'';
    }
  }
  return line;
}

std::string selfPath() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program (/proc/self/exe): " + ec.message());
  return self.string();
}

}  // namespace trot::tools
