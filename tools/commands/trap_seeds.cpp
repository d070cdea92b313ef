#include "trap_seeds.hpp"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "trot/series/progress_bar.hpp"

namespace trot::tools::trap {
namespace fs = std::filesystem;

namespace {

sim::TrapOutcome outcomeNamed(const std::string& name, const std::string& where) {
  for (int k = 0; k <= static_cast<int>(sim::TrapOutcome::Stopped); ++k)
    if (name == sim::trapOutcomeName(static_cast<sim::TrapOutcome>(k))) return static_cast<sim::TrapOutcome>(k);
  throw std::runtime_error(where + ": unknown outcome '" + name + "'");
}

EpisodeRecord parseRow(const std::string& line, const std::string& where) {
  EpisodeRecord e;
  unsigned long long seed = 0;
  char outcome[32] = {};
  int reward = 0;
  const int n = std::sscanf(line.c_str(), "%llu,%d,%d,%d,%d,%31[^,],%d,%lf,%lf,%lf,%lf,%lf,%d,%lf", &seed, &e.phase,
                            &e.setup, &e.robot, &e.episode, outcome, &reward, &e.x, &e.dx, &e.y, &e.trueX, &e.trueSpeed,
                            &e.decisions, &e.robotTimeS);
  if (n != 14) throw std::runtime_error(where + ": expected 14 fields, read " + std::to_string(n));
  e.outcome = outcomeNamed(outcome, where);
  return e;
}

TrainingResult readSeed(const fs::path& dir, std::uint64_t seed) {
  TrainingResult r;
  r.seed = seed;
  r.episodes = readEpisodes(dir / "episodes.csv");
  std::ifstream in(dir / "summary.json");
  if (!in) throw std::runtime_error((dir / "summary.json").string() + ": missing");
  const nlohmann::json s = nlohmann::json::parse(in).at("seeds").at(0);
  r.robotTimeS = s.at("robot_minutes").get<double>() * 60.0;
  r.prelearnRobotTimeS = s.at("prelearn_robot_minutes").get<double>() * 60.0;
  r.wallS = s.at("wall_s").get<double>();
  return r;
}

std::string folderName(int i) {
  char name[16];
  std::snprintf(name, sizeof name, "%03d", i);
  return name;
}

}  // namespace

std::vector<EpisodeRecord> readEpisodes(const fs::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error(csv.string() + ": cannot be read");
  std::vector<EpisodeRecord> out;
  std::string line;
  std::getline(in, line);  // the header
  for (int row = 2; std::getline(in, line); ++row)
    if (!line.empty()) out.push_back(parseRow(line, csv.string() + ":" + std::to_string(row)));
  return out;
}

std::vector<TrainingResult> runSeedTasks(const SeedArguments& arguments, std::uint64_t seed, int count,
                                         const EngineChoice& engine, const fs::path& out) {
  const fs::path root = fs::absolute(out).lexically_normal();
  std::vector<series::Task> tasks;
  for (int i = 0; i < count; ++i) {
    const fs::path dir = root / "seeds" / folderName(i);
    std::vector<std::string> argv = {selfPath(), "experiment", "trap"};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    for (const std::string& a :
         {std::string("--seed"), std::to_string(seed + static_cast<std::uint64_t>(i)), std::string("--seeds"),
          std::string("1"), std::string("--jobs"), std::string("1"), std::string("--out"), dir.string()})
      argv.push_back(a);
    tasks.push_back({argv, dir});
  }
  series::ProgressBar bar = series::ProgressBar::forStderr("seeds");
  const std::vector<series::TaskResult> results = makeEngine(engine, root)->run(tasks, bar.observer());
  bar.finish();
  const std::string failures = series::failureReport(results);
  if (!failures.empty()) throw std::runtime_error("seeds failed:\n" + failures);
  std::vector<TrainingResult> seeds;
  for (int i = 0; i < count; ++i)
    seeds.push_back(readSeed(tasks[static_cast<std::size_t>(i)].dir, seed + static_cast<std::uint64_t>(i)));
  return seeds;
}

}  // namespace trot::tools::trap
