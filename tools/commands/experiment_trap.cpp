// trot experiment trap: learning to trap the ball (Jolly Pochie ch. 4) in the simulator's training
// equipment (sim::TrapRail) with the behaviours' Sarsa(lambda) learner (trot/behaviors/
// trap_learner.hpp). Seeds run in parallel threads; per run it writes episodes.csv (every episode
// of every seed), summary.json (episodes to 80 %, rates per 10 episodes, robot and wall time) and
// the figures: success_rate.png (Fig. 4.5), outcomes.png (Fig. 4.6, the first seed's robot 0) and
// cumulative.png (Fig. 4.8).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "command_registry.hpp"
#include "trap_seeds.hpp"
#include "trap_state_panel.hpp"
#include "trap_training.hpp"
#include "trot/evaluation/line_chart.hpp"

namespace {
using namespace trot::tools::trap;
using trot::evaluation::Curve;
using trot::evaluation::LinePanel;
using trot::sim::TrapOutcome;

struct Options {
  TrainingOptions training;
  std::uint64_t seed = 1;
  int seeds = 1;
  int jobs = 1;
  std::string share = "off";
  std::string prelearn = "none";
  std::string rails = "on";
  std::string out;
  std::string label;  // figure titles
  bool saveWeights = false;
  std::string engine = "threads";  // threads in this process, or tasks of the series engine
  trot::tools::EngineChoice engineChoice;
};

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// The options one seed's process needs to run the same experiment.
SeedArguments seedArguments(const Options& o) {
  const auto& t = o.training;
  SeedArguments a = {"--robots",
                     std::to_string(t.robots),
                     "--group",
                     std::to_string(t.group),
                     "--share",
                     o.share,
                     "--episodes",
                     std::to_string(t.episodes),
                     "--minutes",
                     number(t.minutes),
                     "--prelearn",
                     o.prelearn,
                     "--prelearn-minutes",
                     number(t.prelearnMinutes),
                     "--rails",
                     o.rails,
                     "--kick-min",
                     number(t.rail.kickMinMmS),
                     "--kick-max",
                     number(t.rail.kickMaxMmS),
                     "--near",
                     number(t.rail.nearMm),
                     "--far",
                     number(t.rail.farMm),
                     "--slope-deg",
                     number(t.rail.slopeAngleDeg),
                     "--hold-max-speed",
                     number(t.rail.holdMaxSpeedMmS),
                     "--memory",
                     std::to_string(t.coding.memory),
                     "--alpha",
                     number(t.sarsa.alpha),
                     "--epsilon",
                     number(t.sarsa.epsilon),
                     "--lambda",
                     number(t.sarsa.lambda)};
  if (t.lateral) a.push_back("--lateral");
  if (o.saveWeights) a.push_back("--save-weights");
  if (!t.loadWeights.empty()) a.insert(a.end(), {"--load-weights", std::filesystem::absolute(t.loadWeights).string()});
  if (!o.label.empty()) a.insert(a.end(), {"--label", o.label});
  return a;
}

constexpr int kBlock = 10;   // the paper's success rate per 10 episodes
constexpr int kWindow = 30;  // episodes to 80 %: the first 30-episode window at 80 % or more

std::vector<TrainingResult> runSeeds(const Options& o) {
  std::vector<TrainingResult> results(static_cast<std::size_t>(o.seeds));
  std::atomic<int> next{0};
  std::mutex errorLock;
  std::string error;
  auto worker = [&] {
    for (int i = next++; i < o.seeds; i = next++) {
      try {
        results[static_cast<std::size_t>(i)] = train(o.training, o.seed + static_cast<std::uint64_t>(i));
      } catch (const std::exception& e) {
        const std::lock_guard<std::mutex> lock(errorLock);
        error = e.what();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, std::min(o.jobs, o.seeds)); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (!error.empty()) throw std::runtime_error(error);
  return results;
}

void writeCsv(const std::string& path, const std::vector<TrainingResult>& results) {
  std::ofstream out(path);
  out << "seed,phase,setup,robot,episode,outcome,reward,x,dx,y,true_x,true_speed,decisions,robot_time_s\n";
  char line[256];
  for (const auto& r : results)
    for (const auto& e : r.episodes) {
      std::snprintf(line, sizeof line, "%llu,%d,%d,%d,%d,%s,%d,%.1f,%.1f,%.1f,%.1f,%.1f,%d,%.2f\n",
                    static_cast<unsigned long long>(r.seed), e.phase, e.setup, e.robot, e.episode,
                    trot::sim::trapOutcomeName(e.outcome), e.outcome == TrapOutcome::Held ? 1 : -1, e.x, e.dx, e.y,
                    e.trueX, e.trueSpeed, e.decisions, e.robotTimeS);
      out << line;
    }
}

struct Spread {
  std::vector<double> x, mean, low, high;
};

// Mean and the 10-90 % range over seeds of per-seed series, as long as every seed has a value.
Spread spread(const std::vector<std::vector<double>>& perSeed, double xStep, double xStart) {
  Spread s;
  std::size_t n = perSeed.empty() ? 0 : perSeed.front().size();
  for (const auto& v : perSeed) n = std::min(n, v.size());
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> col;
    for (const auto& v : perSeed) col.push_back(v[i]);
    std::sort(col.begin(), col.end());
    double sum = 0.0;
    for (double c : col) sum += c;
    s.x.push_back(xStart + xStep * static_cast<double>(i));
    s.mean.push_back(sum / static_cast<double>(col.size()));
    s.low.push_back(col[static_cast<std::size_t>(0.1 * static_cast<double>(col.size() - 1))]);
    s.high.push_back(col[static_cast<std::size_t>(std::ceil(0.9 * static_cast<double>(col.size() - 1)))]);
  }
  return s;
}

Curve curve(const std::string& name, std::array<int, 3> bgr, const Spread& s) {
  return Curve{name, bgr, s.x, s.mean, s.low, s.high};
}

const std::array<int, 3> kAlColour{200, 90, 40}, kPlColour{40, 120, 220};

void successFigure(const Options& o, const std::vector<TrainingResult>& results) {
  LinePanel p;
  p.title = (o.label.empty() ? std::string("success rate per 10 episodes") : o.label) + " (" +
            std::to_string(results.size()) + " seeds, 10-90 %)";
  p.xLabel = "episodes";
  p.yLabel = "success rate";
  double xMax = 0.0;
  for (int robot = 0; robot < o.training.robots; ++robot) {
    std::vector<std::vector<double>> rates;
    for (const auto& r : results) rates.push_back(blockRates(r.episodes, robot, kBlock));
    const Spread s = spread(rates, kBlock, kBlock);
    if (!s.x.empty()) xMax = std::max(xMax, s.x.back());
    p.curves.push_back(curve(o.training.robots == 1 ? "robot"
                             : robot == 0           ? "AL"
                                                    : "PL",
                             robot == 0 ? kAlColour : kPlColour, s));
  }
  p.xMax = std::max(10.0, xMax);
  trot::evaluation::writeLinePanels(o.out + "/success_rate.png", {p});
}

void outcomesFigure(const Options& o, const TrainingResult& first) {
  std::vector<LinePanel> panels;
  for (int q = 0; q < 4; ++q) {
    LinePanel p = statePanel("episodes " + std::to_string(q * 50 + 1) + "-" + std::to_string(q * 50 + 50) + " (seed " +
                             std::to_string(first.seed) + ")");
    p.markerNames = {"success", "failed trap", "collision / stopped"};
    for (const auto& e : first.episodes) {
      if (e.phase != 1 || e.setup != 0 || e.robot != 0 || e.episode <= q * 50 || e.episode > q * 50 + 50) continue;
      const auto m = e.outcome == TrapOutcome::Held     ? trot::evaluation::Marker::Circle
                     : e.outcome == TrapOutcome::Failed ? trot::evaluation::Marker::Cross
                                                        : trot::evaluation::Marker::Triangle;
      p.points.push_back({e.x, e.dx, m});
    }
    panels.push_back(p);
  }
  trot::evaluation::writeLinePanels(o.out + "/outcomes.png", panels, 2);
}

// Successes of every robot of set-up 0 over robot time, sampled each minute.
std::vector<double> cumulative(const TrainingResult& r, double minutes) {
  std::vector<double> out(static_cast<std::size_t>(std::floor(minutes)) + 1, 0.0);
  for (const auto& e : r.episodes)
    if (e.phase == 1 && e.setup == 0 && e.outcome == TrapOutcome::Held)
      for (auto m = static_cast<std::size_t>(std::ceil(e.robotTimeS / 60.0)); m < out.size(); ++m) out[m] += 1.0;
  return out;
}

void cumulativeFigure(const Options& o, const std::vector<TrainingResult>& results) {
  double minutes = o.training.minutes;
  if (minutes <= 0.0)
    for (const auto& r : results) minutes = std::max(minutes, r.robotTimeS / 60.0);
  double shortest = minutes;
  for (const auto& r : results) shortest = std::min(shortest, r.robotTimeS / 60.0);
  std::vector<std::vector<double>> series;
  for (const auto& r : results) series.push_back(cumulative(r, shortest));
  const Spread s = spread(series, 1.0, 0.0);
  LinePanel p;
  p.title = (o.label.empty() ? std::string("total successful traps") : o.label) + " (" +
            std::to_string(results.size()) + " seeds, 10-90 %)";
  p.xLabel = "robot time (min)";
  p.yLabel = "successes";
  p.xMax = std::max(1.0, shortest);
  p.yMax =
      s.high.empty() ? 1.0 : std::max(1.0, std::ceil(*std::max_element(s.high.begin(), s.high.end()) / 50.0) * 50.0);
  p.curves.push_back(curve("all robots of the set-up", kAlColour, s));
  trot::evaluation::writeLinePanels(o.out + "/cumulative.png", {p});
}

nlohmann::json summary(const Options& o, const std::vector<TrainingResult>& results, double wallS) {
  nlohmann::json seeds = nlohmann::json::array();
  std::vector<int> to80;
  double robotS = 0.0;
  for (const auto& r : results) {
    int held = 0, n = 0;
    for (const auto& e : r.episodes)
      if (e.phase == 1) {
        ++n;
        held += e.outcome == TrapOutcome::Held ? 1 : 0;
      }
    const int e80 = episodesToRate(r.episodes, 0, 0.8, kWindow);
    if (e80 > 0) to80.push_back(e80);
    robotS += r.robotTimeS;
    nlohmann::json rates = nlohmann::json::array();
    for (int robot = 0; robot < o.training.robots; ++robot) rates.push_back(blockRates(r.episodes, robot, kBlock));
    seeds.push_back({{"seed", r.seed},
                     {"episodes", n},
                     {"held", held},
                     {"episodes_to_80_percent", e80},
                     {"rates_per_10_episodes", rates},
                     {"robot_minutes", r.robotTimeS / 60.0},
                     {"prelearn_robot_minutes", r.prelearnRobotTimeS / 60.0},
                     {"wall_s", r.wallS}});
  }
  std::sort(to80.begin(), to80.end());
  const auto median = to80.empty() ? -1 : to80[to80.size() / 2];
  return {{"robots", o.training.robots},
          {"group", o.training.group},
          {"share", o.share},
          {"prelearn", o.prelearn},
          {"lateral", o.training.lateral},
          {"rails", o.training.rail.rails},
          {"seeds", seeds},
          {"seeds_reaching_80_percent", to80.size()},
          {"median_episodes_to_80_percent", median},
          {"window_for_80_percent", kWindow},
          {"robot_minutes_total", robotS / 60.0},
          {"wall_s", wallS}};
}

void run(Options o) {
  const SeedArguments forwarded = seedArguments(o);
  o.training.share = o.share == "on";
  o.training.rail.rails = o.rails == "on";
  o.training.prelearn = o.prelearn == "solo" ? Prelearn::Solo : o.prelearn == "pair" ? Prelearn::Pair : Prelearn::None;
  if (o.training.lateral) {
    o.training.coding.dims = 3;
    o.training.rail.rails = false;
  }
  checkOptions(o.training);
  if (o.engine != "threads" && o.out.empty()) throw std::invalid_argument("--engine " + o.engine + " needs --out");
  if (!o.out.empty()) {
    std::filesystem::create_directories(o.out);
    if (o.saveWeights) o.training.weightsDir = o.out;
  }
  const auto wall0 = std::chrono::steady_clock::now();
  o.engineChoice.engine = o.engine;
  o.engineChoice.jobs = o.jobs;
  const std::vector<TrainingResult> results =
      o.engine == "threads" ? runSeeds(o) : runSeedTasks(forwarded, o.seed, o.seeds, o.engineChoice, o.out);
  const double wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const nlohmann::json s = summary(o, results, wallS);
  std::cout << "seeds " << results.size() << ", reaching 80 % (30-episode window): " << s["seeds_reaching_80_percent"]
            << ", median episodes to 80 %: " << s["median_episodes_to_80_percent"] << ", robot time "
            << s["robot_minutes_total"].get<double>() << " min, wall " << wallS << " s\n";
  for (const auto& seed : s["seeds"])
    std::cout << "  seed " << seed["seed"] << ": " << seed["held"] << "/" << seed["episodes"]
              << " held, to 80 %: " << seed["episodes_to_80_percent"] << ", " << seed["robot_minutes"].get<double>()
              << " robot min\n";
  if (o.out.empty()) return;
  writeCsv(o.out + "/episodes.csv", results);
  std::ofstream(o.out + "/summary.json") << s.dump(1) << "\n";
  successFigure(o, results);
  outcomesFigure(o, results.front());
  cumulativeFigure(o, results);
}

void setup(CLI::App& root) {
  auto o = std::make_shared<Options>();
  auto& group = trot::tools::subcommandGroup(root, "experiment", "experiments that produce the READMEs' figures");
  auto* cmd = group.add_subcommand("trap", "learning to trap the ball (Jolly Pochie ch. 4) on the simulator's rails");
  auto& t = o->training;
  cmd->add_option("--robots", t.robots, "1: one robot and the slope; 2: active and passive learner")
      ->check(CLI::Range(1, 2));
  cmd->add_option("--group", t.group, "set-ups trained side by side (with --share on all robots share)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--share", o->share, "experience sharing at each episode's end")->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--episodes", t.episodes, "stop after this many episodes of robot 0")->check(CLI::Range(0, 1000000));
  cmd->add_option("--minutes", t.minutes, "stop after this much robot time per set-up")
      ->check(CLI::Range(0.0, 10000.0));
  cmd->add_option("--prelearn", o->prelearn, "pre-learning: none, solo (each robot on a slope) or pair")
      ->check(CLI::IsMember({"none", "solo", "pair"}));
  cmd->add_option("--prelearn-minutes", t.prelearnMinutes, "robot minutes of pre-learning")
      ->check(CLI::Range(0.1, 10000.0));
  cmd->add_option("--rails", o->rails, "off: the ball may arrive off the line (ch. 4.7)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_flag("--lateral", t.lateral, "no rails, and the lateral offset in the state (3-D tile coding)");
  cmd->add_option("--kick-min", t.rail.kickMinMmS, "slowest kick, mm/s")->check(CLI::Range(50.0, 5000.0));
  cmd->add_option("--kick-max", t.rail.kickMaxMmS, "fastest kick, mm/s")->check(CLI::Range(50.0, 5000.0));
  cmd->add_option("--near", t.rail.nearMm, "nearest start to the slope or partner, mm")
      ->check(CLI::Range(100.0, 3000.0));
  cmd->add_option("--far", t.rail.farMm, "farthest start to the slope or partner, mm")
      ->check(CLI::Range(100.0, 3000.0));
  cmd->add_option("--slope-deg", t.rail.slopeAngleDeg, "the slope's angle")->check(CLI::Range(1.0, 45.0));
  cmd->add_option("--hold-max-speed", t.rail.holdMaxSpeedMmS, "fastest ball the trap holds, mm/s")
      ->check(CLI::Range(0.0, 10000.0));
  cmd->add_option("--memory", t.coding.memory, "hashed tiles (weights)")->check(CLI::Range(16, 1 << 24));
  cmd->add_option("--alpha", t.sarsa.alpha, "Sarsa step size")->check(CLI::Range(0.001, 1.0));
  cmd->add_option("--epsilon", t.sarsa.epsilon, "exploration")->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--lambda", t.sarsa.lambda, "trace decay")->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--load-weights", t.loadWeights, "start every learner from this weights file")
      ->check(CLI::ExistingFile);
  cmd->add_option("--seed", o->seed, "first seed");
  cmd->add_option("--seeds", o->seeds, "seeds seed, seed+1, ...")->check(CLI::Range(1, 10000));
  cmd->add_option("--jobs", o->jobs, "seeds run at once (threads, or local processes)")->check(CLI::Range(1, 256));
  cmd->add_option("--engine", o->engine,
                  "threads (in this process), local (one process a seed) or slurm (one job array); local and slurm "
                  "put each seed in OUT/seeds/NNN")
      ->check(CLI::IsMember({"threads", "local", "slurm"}));
  auto& engineChoice = o->engineChoice;
  cmd->add_option("--partition", engineChoice.partition,
                  "slurm: partition (default: TROT_SLURM_PARTITION, else the cluster's)");
  cmd->add_option("--account", engineChoice.account, "slurm: account (default: TROT_SLURM_ACCOUNT, else the user's)");
  cmd->add_option("--shared", engineChoice.shared,
                  "slurm: a folder every node mounts (default: TROT_SLURM_SHARED, else OUT/slurm)");
  cmd->add_option("--slurm-arg", engineChoice.slurmArgs, "slurm: one more sbatch option (repeatable)");
  cmd->add_option("--label", o->label, "the figures' title");
  cmd->add_flag("--save-weights", o->saveWeights,
                "write each learner's weights files to --out (pre-learnt ones are loaded back from them)");
  cmd->add_option("--out", o->out, "folder for episodes.csv, summary.json, the PNGs and the weights files");
  cmd->callback(trot::tools::reportingErrors("trot experiment trap", [o] { run(*o); }));
}
}  // namespace

TROT_COMMAND("experiment-trap", setup);
