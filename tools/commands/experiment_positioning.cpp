// trot experiment positioning: UChile, section IV. Two field players stand still, a third places
// itself with the team's potential fields: five sets of standing positions, ten start positions of
// the third each. A final position is good when the three robots' field coverage (coverage.hpp)
// is within --margin of the best place for the third robot that a grid search finds; the paper
// judged 48 of 50 good. Then the second test: all three place themselves, ten trials, and how
// often one ends at the field edge.
//
// The robots run the team's own Lua (its root strategy, roles, formations and potential fields)
// on perfect self-localisation and team messages, and move as their walk requests say (the
// kinematic world of `trot behave`, not the simulator): what is judged is where the potential
// fields put a robot. The one with the ball is a standing robot, so the mover is never the chaser.
// Each set of standing positions, and the second test, is one task on either engine.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "command_registry.hpp"
#include "series_run.hpp"
#include "trot/behaviors/lua_behavior.hpp"
#include "trot/behaviors/lua_engine.hpp"
#include "trot/behaviors/world_input.hpp"
#include "trot/evaluation/bar_chart.hpp"
#include "trot/evaluation/coverage.hpp"
#include "trot/evaluation/match_metrics.hpp"
#include "trot/evaluation/teams.hpp"
#include "trot/series/progress_bar.hpp"

namespace {
using namespace trot;
namespace fs = std::filesystem;
using json = nlohmann::json;
using evaluation::Point;

struct Options {
  std::string team = "lua";
  double seconds = 30.0;
  double margin = 0.10;
  double edgeMm = 250.0;
  std::uint64_t seed = 1;
  int only = -1;  // internal: run one task (0-4: a standing set, 5: all three placing) into --out
  std::string out = "experiment_positioning";
  tools::EngineChoice engine;
};

constexpr int kSets = 5;
constexpr double kTickS = 0.04;
// The team frame, own goal at -x. Robot A has the ball at its feet; B stands elsewhere.
constexpr Point kStanding[kSets][2] = {{{1200, 300}, {-1500, -400}},
                                       {{-600, 900}, {1500, -600}},
                                       {{2000, -1000}, {-1200, 0}},
                                       {{-1800, -1200}, {600, 600}},
                                       {{0, 0}, {-1000, 1000}}};
constexpr Point kStarts[10] = {{-2000, 0},   {-1000, -1200}, {-1000, 1200}, {0, -1500},    {0, 1500},
                               {1000, -800}, {1000, 800},    {2000, 0},     {-2200, 1400}, {1800, -1400}};

struct Robot {
  int player = 2;
  Pose2 pose;
  bool moves = false;
  std::unique_ptr<behaviors::LuaEngine> engine;
  Rng rng{1};
};

class Trial {
 public:
  Trial(const std::string& folder, std::vector<Robot> robots, Point ball) : robots_(std::move(robots)), ball_(ball) {
    behaviors::EngineLimits limits;
    limits.tickWallUs = 10'000'000;  // a loaded host must not abort ticks: the result is the instructions'
    limits.loadWallUs = 60'000'000;
    for (Robot& r : robots_) {
      if (!r.moves) continue;
      r.engine = std::make_unique<behaviors::LuaEngine>(limits, &r.rng);
      if (!r.engine->load({{folder}, folder + "/main.lua", "team"}))
        throw std::runtime_error("team " + folder + ": " + r.engine->error().text());
    }
  }

  void run(double seconds) {
    const int ticks = static_cast<int>(seconds / kTickS);
    for (int n = 1; n <= ticks; ++n)
      for (Robot& r : robots_)
        if (r.moves) tick(r, n);
  }
  const std::vector<Robot>& robots() const { return robots_; }

 private:
  void tick(Robot& r, int n) {
    frame_.cycle = static_cast<std::uint64_t>(n);
    frame_.time = static_cast<hal::TimeNs>(n * kTickS * 1e9);
    frame_.frameTimestamp = frame_.time;
    pose_.pose = r.pose;
    pose_.confidence = 1.0F;
    const double c = std::cos(r.pose.theta), s = std::sin(r.pose.theta);
    const double dx = ball_.x - r.pose.x, dy = ball_.y - r.pose.y;
    ballModel_.seenThisFrame = true;
    ballModel_.fieldPosition = {static_cast<float>(ball_.x), static_cast<float>(ball_.y)};
    ballModel_.position = {static_cast<float>(c * dx + s * dy), static_cast<float>(-s * dx + c * dy)};
    ballModel_.confidence = 1.0F;
    ballModel_.lastSeen = frame_.time;
    teamBall_.valid = true;
    teamBall_.position = ballModel_.fieldPosition;
    teamBall_.confidence = 1.0F;
    teamBall_.contributors = 3;
    mates_.mates.clear();
    for (const Robot& m : robots_) {
      if (&m == &r) continue;
      Teammate* t = mates_.mates.emplace();
      t->player = static_cast<std::uint8_t>(m.player);
      t->pose = m.pose;
      t->poseConfidence = 1.0F;
      t->ball = ballModel_.fieldPosition;
      t->ballConfidence = 1.0F;
      t->received = frame_.time;
      t->ballDistanceMm = static_cast<float>(std::hypot(ball_.x - m.pose.x, ball_.y - m.pose.y));
    }
    game_.state = GamePhaseState::Playing;
    game_.ownGoalSign = -1.0F;  // defends -x: the team frame is the field frame
    game_.secsRemaining = 300;
    identity_.team = 2;
    identity_.player = static_cast<std::uint8_t>(r.player);
    const behaviors::WorldInput input{&frame_,   &pose_, &ballModel_, &teamBall_, &mates_,
                                      &players_, &game_, &motion_,    &identity_, role_};
    requests_.beginTick();
    if (!r.engine->tick(input, requests_)) throw std::runtime_error("tick: " + r.engine->error().text());
    if (requests_.motionSet && requests_.kind == MotionKind::Walk) {
      const double vx = requests_.walk.x, vy = requests_.walk.y;
      r.pose.x += static_cast<float>((c * vx - s * vy) * kTickS);
      r.pose.y += static_cast<float>((s * vx + c * vy) * kTickS);
      r.pose.theta = static_cast<float>(std::remainder(r.pose.theta + requests_.walk.theta * kTickS, 2.0 * M_PI));
    }
  }

  std::vector<Robot> robots_;
  Point ball_;
  FrameInfo frame_;
  RobotPose pose_;
  BallModel ballModel_;
  TeamBall teamBall_;
  TeammateStates mates_;
  PlayerPercepts players_;
  GameState game_;
  MotionInfo motion_;
  RobotIdentity identity_;
  PlayerRole role_ = PlayerRole::None;
  behaviors::Requests requests_;
};

Robot robotAt(int player, Point p, bool moves, std::uint64_t seed) {
  Robot r;
  r.player = player;
  r.pose = {static_cast<float>(p.x), static_cast<float>(p.y), 0.0F};
  r.moves = moves;
  r.rng.reseed(seed);
  return r;
}

Point at(const Robot& r) { return {r.pose.x, r.pose.y}; }
json pointJson(Point p) { return json::array({std::round(p.x), std::round(p.y)}); }

// One set: the standing pair and ten starts of the third robot.
json runSet(const std::string& folder, int set, const Options& o, const evaluation::Coverage& coverage) {
  const Point a = kStanding[set][0], b = kStanding[set][1];
  const Point ball{a.x + 150.0, a.y};
  double bestCost = 0.0;
  const Point best = coverage.best({a, b}, 100.0, 150.0, bestCost);
  json trials = json::array();
  for (int k = 0; k < 10; ++k) {
    std::vector<Robot> robots;
    robots.push_back(robotAt(2, a, false, 0));
    robots.push_back(robotAt(3, b, false, 0));
    robots.push_back(robotAt(4, kStarts[k], true, o.seed + static_cast<std::uint64_t>(k)));
    Trial trial(folder, std::move(robots), ball);
    trial.run(o.seconds);
    const Point end = at(trial.robots()[2]);
    const double cost = coverage.cost({a, b, end});
    trials.push_back({{"start", pointJson(kStarts[k])},
                      {"end", pointJson(end)},
                      {"coverage_mm", evaluation::rounded(cost, 1)},
                      {"good", cost <= bestCost * (1.0 + o.margin)}});
  }
  return {{"set", set + 1},
          {"standing", {pointJson(a), pointJson(b)}},
          {"ball", pointJson(ball)},
          {"best", pointJson(best)},
          {"best_coverage_mm", evaluation::rounded(bestCost, 1)},
          {"trials", trials}};
}

bool atEdge(Point p, const evaluation::Geometry& g, double edgeMm) {
  return std::abs(p.x) > g.halfLength - edgeMm || std::abs(p.y) > g.halfWidth - edgeMm;
}

// The second test: all three place themselves from seeded start positions, the ball at a
// standing spot none of them starts on.
json runAllPlacing(const std::string& folder, const Options& o, const evaluation::Geometry& g) {
  json trials = json::array();
  Rng rng(o.seed);
  for (int k = 0; k < 10; ++k) {
    std::vector<Robot> robots;
    for (int p = 2; p <= 4; ++p)
      robots.push_back(robotAt(p, {rng.uniform(-2400.0, 2400.0), rng.uniform(-1500.0, 1500.0)}, true,
                               o.seed * 100 + static_cast<std::uint64_t>(k * 3 + p)));
    const Point ball{rng.uniform(-1500.0, 1500.0), rng.uniform(-1000.0, 1000.0)};
    json starts = json::array();
    for (const Robot& r : robots) starts.push_back(pointJson(at(r)));
    Trial trial(folder, std::move(robots), ball);
    trial.run(o.seconds);
    json ends = json::array();
    int edge = 0;
    for (const Robot& r : trial.robots()) {
      ends.push_back(pointJson(at(r)));
      edge += atEdge(at(r), g, o.edgeMm);
    }
    trials.push_back({{"ball", pointJson(ball)}, {"start", starts}, {"end", ends}, {"at_edge", edge}});
  }
  return {{"trials", trials}};
}

std::string teamFolder(const Options& o, const fs::path& into) {
  const evaluation::Team team = evaluation::parseTeam(o.team);
  if (team.engine != "lua") throw std::invalid_argument("--team must be a Lua team, not " + o.team);
  return team.behaviors.empty() ? behaviors::defaultBehaviorsDir() : evaluation::behaviorsFolder(team.behaviors, into);
}

int runOne(const Options& o) {
  fs::create_directories(o.out);
  const evaluation::Geometry g = evaluation::Geometry::of(loadField(defaultFieldPath()));
  const evaluation::Coverage coverage(g, 100.0);
  // A folder: the experiment's top level has extracted any revision already.
  const std::string folder = teamFolder(o, o.out);
  const json result = o.only < kSets ? runSet(folder, o.only, o, coverage) : runAllPlacing(folder, o, g);
  std::ofstream(fs::path(o.out) / "result.json") << result.dump(2) << "\n";
  return 0;
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string markdown(const json& sets, const json& all, int good, int edgeTrials, const Options& o,
                     const std::string& command) {
  std::ostringstream md;
  md << "# UChile, section IV: positioning by potential fields (ours beside the paper's)\n\n"
     << "Good: the three robots' field coverage (mean distance from a 100 mm grid over the field to the nearest "
        "robot) within "
     << o.margin * 100 << " % of the best place for the third robot (grid search, 100 mm). " << o.seconds
     << " s per trial; the team: " << o.team << ".\n\n    " << command << "\n\n"
     << "| test | ours | paper |\n| --- | --- | --- |\n"
     << "| two standing, the third placing itself: good final positions | " << good << " of 50 | 48 of 50 |\n"
     << "| all three placing themselves: trials with a robot at the field edge (within " << o.edgeMm << " mm) | "
     << edgeTrials << " of 10 | 5 of 10 |\n\n## Sets of standing positions\n\n"
     << "| set | standing (A with the ball, B) | best third | best coverage mm | good | mean coverage mm |\n"
     << "| --- | --- | --- | --- | --- | --- |\n";
  for (const json& s : sets) {
    int n = 0;
    double sum = 0.0;
    for (const json& t : s["trials"]) n += t["good"].get<bool>(), sum += t["coverage_mm"].get<double>();
    md << "| " << s["set"] << " | " << s["standing"][0].dump() << " " << s["standing"][1].dump() << " | "
       << s["best"].dump() << " | " << s["best_coverage_mm"] << " | " << n << " of 10 | " << number(sum / 10.0)
       << " |\n";
  }
  md << "\n## All three placing themselves\n\n| trial | ball | end positions | at the edge |\n| --- | --- | --- | --- "
        "|\n";
  int k = 1;
  for (const json& t : all["trials"])
    md << "| " << k++ << " | " << t["ball"].dump() << " | " << t["end"].dump() << " | " << t["at_edge"] << " |\n";
  md << "\n![coverage per set](coverage.png)\n";
  return md.str();
}

std::string describe(const Options& o) {
  return tools::commandLine({"trot", "experiment", "positioning", "--team", o.team, "--seconds", number(o.seconds),
                             "--margin", number(o.margin), "--seed", std::to_string(o.seed), "--engine",
                             o.engine.engine, "--out", o.out});
}

int runAll(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path out = fs::absolute(o.out).lexically_normal();
  fs::create_directories(out);
  const std::string folder = teamFolder(o, out / "teams");
  std::vector<series::Task> tasks;
  for (int k = 0; k <= kSets; ++k) {
    const fs::path dir = out / (k < kSets ? "set-" + std::to_string(k + 1) : std::string("all-placing"));
    tasks.push_back({{tools::selfPath(), "experiment", "positioning", "--team", folder, "--seconds", number(o.seconds),
                      "--margin", number(o.margin), "--edge-mm", number(o.edgeMm), "--seed", std::to_string(o.seed),
                      "--only", std::to_string(k), "--out", dir.string()},
                     dir});
  }
  const auto engine = tools::makeEngine(o.engine, out);
  series::ProgressBar bar = series::ProgressBar::forStderr("tasks");
  const std::vector<series::TaskResult> results = engine->run(tasks, bar.observer());
  bar.finish();
  const std::string failures = series::failureReport(results);
  if (!failures.empty()) {
    std::cerr << failures;
    return 1;
  }
  json sets = json::array();
  int good = 0;
  for (int k = 0; k < kSets; ++k) {
    sets.push_back(json::parse(std::ifstream(tasks[static_cast<std::size_t>(k)].dir / "result.json")));
    for (const json& t : sets.back()["trials"]) good += t["good"].get<bool>();
  }
  const json all = json::parse(std::ifstream(tasks.back().dir / "result.json"));
  int edgeTrials = 0;
  for (const json& t : all["trials"]) edgeTrials += t["at_edge"].get<int>() > 0;
  const std::string command = describe(o);
  const json table = {{"good", good},           {"of", 50},           {"paper_good", 48}, {"edge_trials", edgeTrials},
                      {"paper_edge_trials", 5}, {"margin", o.margin}, {"sets", sets},     {"all_placing", all}};
  std::ofstream(out / "table.json") << table.dump(2) << "\n";
  std::ofstream(out / "table.md") << markdown(sets, all, good, edgeTrials, o, command);
  std::ofstream(out / "command.txt") << command << "\n";
  evaluation::BarChart chart;
  chart.title = "coverage per set (mm, lower is better): best third place and the mean of the ten trials";
  evaluation::BarSeries best{"best", {80, 160, 60}, {}, {}}, mean{"trials' mean", {60, 60, 200}, {}, {}};
  for (const json& s : sets) {
    chart.labels.push_back("set " + std::to_string(s["set"].get<int>()));
    best.values.push_back(s["best_coverage_mm"].get<double>());
    double sum = 0.0;
    for (const json& t : s["trials"]) sum += t["coverage_mm"].get<double>();
    mean.values.push_back(sum / 10.0);
  }
  chart.series = {best, mean};
  evaluation::writeBarCharts((out / "coverage.png").string(), {chart});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  tools::writeRunJson(out, o.engine, wall, {results});
  std::cout << good << " of 50 good (paper 48), " << edgeTrials
            << " of 10 with a robot at the edge (paper 5): " << (out / "table.md").string() << std::endl;
  return 0;
}

void setup(CLI::App& root) {
  auto& group = trot::tools::subcommandGroup(root, "experiment", "experiments that produce the READMEs' figures");
  auto* cmd =
      group.add_subcommand("positioning", "UChile section IV: placing by potential fields, judged by field coverage");
  auto o = std::make_shared<Options>();
  cmd->add_option("--team", o->team, "the Lua team: lua, baseline, rev:REV or a folder");
  cmd->add_option("--seconds", o->seconds, "time each trial runs")->check(CLI::Range(1.0, 600.0));
  cmd->add_option("--margin", o->margin, "good: coverage within this fraction of the best place's")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--edge-mm", o->edgeMm, "a robot this close to a field line is at the edge")
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_option("--seed", o->seed, "seed of the start positions of the second test and of the robots");
  cmd->add_option("--only", o->only, "one task only (0-4: a set of standing positions, 5: all three placing)")
      ->check(CLI::Range(0, kSets));
  cmd->add_option("--out", o->out, "output folder (table.md, table.json, coverage.png, command.txt)");
  tools::addEngineOptions(*cmd, o->engine);
  cmd->callback(trot::tools::reportingErrors(
      "trot experiment positioning", [o] { trot::tools::exitCode() = o->only >= 0 ? runOne(*o) : runAll(*o); }));
}
}  // namespace

TROT_COMMAND("experiment-positioning", setup);
