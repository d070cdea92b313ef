// trot experiment strategies: NUbots 2006, section 4. Two teams with the same skills play games
// of 5 minutes, 4 against 4 with stationary goalkeepers: the control games (both teams playing the
// sweeper strategy), then red playing offensive, then red playing hold, blue always sweeper.
// Prints Tables 1 (wins), 2 (goals and margin) and 3 (shots at goal, pass catch, pass near) and
// the ball-position histograms of Figure 2 beside the paper's numbers.
//
// Each strategy is a copy of the team's behaviour folder whose rules/strategy_rules.lua fixes the
// strategy (no switching on score and time); the three series run as one batch on either engine.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "command_registry.hpp"
#include "series_run.hpp"
#include "trot/behaviors/lua_behavior.hpp"
#include "trot/evaluation/bar_chart.hpp"
#include "trot/evaluation/series_report.hpp"
#include "trot/evaluation/teams.hpp"

namespace {
using namespace trot;
namespace fs = std::filesystem;
using json = nlohmann::json;

struct Options {
  std::string team = "lua";
  int games = 10;
  double minutes = 5.0;
  std::uint64_t seed = 1;
  int threads = 1;
  std::string out = "experiment_strategies";
  tools::EngineChoice engine;
};

struct Condition {
  const char* name;   // folder and column
  const char* title;  // the paper's column
  const char* red;    // red's strategy; blue plays sweeper
};
constexpr Condition kConditions[] = {
    {"control", "Control Matches", "sweeper"}, {"offensive", "Red Off", "offensive"}, {"hold", "Red Def", "hold"}};

// NUbots 2006, Tables 1-3 (the Red Off and Red Def sets were 5 games each). Mean and sd.
const json kPaper = json::parse(R"({
  "control":   {"wins": {"red": 4, "blue": 3, "draw": 3},
                "goals": {"red": [1.3, 1.160], "blue": [1.4, 0.9949], "margin": [1.1, 0.994]},
                "shots": {"red": [2.2, 1.317], "blue": [1.9, 1.287]},
                "pass_catch": {"red": [0.1, 0.317], "blue": [0.2, 0.422]},
                "pass_near": {"red": [0.7, 0.483], "blue": [0.8, 0.634]}},
  "offensive": {"wins": {"red": 0, "blue": 3, "draw": 2},
                "goals": {"red": [0.6, 0.894], "blue": [2.0, 1.225], "margin": [1.4, 1.341]},
                "shots": {"red": [0.8, 0.837], "blue": [3.8, 1.095]},
                "pass_catch": {"red": [0.0, 0.0], "blue": [0.4, 0.578]},
                "pass_near": {"red": [0.6, 0.578], "blue": [1.0, 1.0]}},
  "hold":      {"wins": {"red": 1, "blue": 2, "draw": 2},
                "goals": {"red": [1.0, 0.707], "blue": [1.4, 0.894], "margin": [0.6, 0.548]},
                "shots": {"red": [1.6, 1.140], "blue": [1.6, 0.894]},
                "pass_catch": {"red": [0.0, 0.0], "blue": [0.2, 0.447]},
                "pass_near": {"red": [0.0, 0.0], "blue": [0.4, 0.5478]}}
})");

// The team's folder with its strategy fixed.
std::string strategyFolder(const std::string& base, const fs::path& into, const std::string& strategy) {
  const fs::path dir = into / strategy;
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(base, dir, fs::copy_options::recursive);
  std::ofstream(dir / "rules" / "strategy_rules.lua")
      << "-- Written by trot experiment strategies: the strategy stays " << strategy << " all game.\n"
      << "return { initial = \"" << strategy << "\", rules = {} }\n";
  return dir.string();
}

std::string baseFolder(const std::string& spec, const fs::path& into) {
  const evaluation::Team team = evaluation::parseTeam(spec);
  if (team.engine != "lua") throw std::invalid_argument("--team must be a Lua team, not " + spec);
  return team.behaviors.empty() ? behaviors::defaultBehaviorsDir() : evaluation::behaviorsFolder(team.behaviors, into);
}

std::string paperCell(const json& pair) {
  std::ostringstream s;
  s << pair[0].get<double>() << " ± " << pair[1].get<double>();
  return s.str();
}

json stat(const json& series, const char* team, const char* metric) { return series["aggregates"][team][metric]; }

json conditionTables(const json& series) {
  const json& r = series["results"]["A"];
  return {{"wins", {{"red", r["wins"]}, {"blue", r["losses"]}, {"draw", r["draws"]}}},
          {"goals",
           {{"red", stat(series, "A", "goals")}, {"blue", stat(series, "B", "goals")}, {"margin", series["margin"]}}},
          {"shots", {{"red", stat(series, "A", "shots")}, {"blue", stat(series, "B", "shots")}}},
          {"pass_catch", {{"red", stat(series, "A", "pass_catch")}, {"blue", stat(series, "B", "pass_catch")}}},
          {"pass_near", {{"red", stat(series, "A", "pass_near")}, {"blue", stat(series, "B", "pass_near")}}},
          {"ball_bins", series["aggregates"]["A"]["ball_bins"]["mean"]},
          {"ball_thirds", series["aggregates"]["A"]["ball_thirds"]["mean"]},
          {"games", series["played"]}};
}

std::string markdown(const json& ours, const Options& o, const std::string& command) {
  std::ostringstream md;
  md << "# NUbots 2006, section 4: strategies (ours beside the paper's)\n\n"
     << o.games << " games of " << o.minutes << " minutes per set, 4 against 4, stationary goalkeepers, blue plays "
     << "sweeper; the team: " << o.team << ". The paper's Red Off and Red Def sets were 5 games each.\n\n    "
     << command << "\n\n## Table 1: wins\n\n| team |";
  for (const Condition& c : kConditions) md << " " << c.title << " (ours) | (paper) |";
  md << "\n| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const char* team : {"red", "blue", "draw"}) {
    md << "| " << team << " |";
    for (const Condition& c : kConditions)
      md << " " << ours[c.name]["wins"][team] << " | " << kPaper[c.name]["wins"][team] << " |";
    md << "\n";
  }
  auto table = [&](const char* heading, std::vector<std::pair<const char*, const char*>> rows) {
    md << "\n## " << heading << "\n\n| |";
    for (const Condition& c : kConditions) md << " " << c.title << " (ours) | (paper) |";
    md << "\n| --- | --- | --- | --- | --- | --- | --- |\n";
    for (const auto& [metric, team] : rows) {
      md << "| " << metric << ", " << team << " |";
      for (const Condition& c : kConditions)
        md << " " << evaluation::meanSd(ours[c.name][metric][team]) << " | " << paperCell(kPaper[c.name][metric][team])
           << " |";
      md << "\n";
    }
  };
  table("Table 2: goals per game (mean ± sd) and the margin",
        {{"goals", "red"}, {"goals", "blue"}, {"goals", "margin"}});
  table("Table 3: shots at goal, pass (catch), pass (near) per game", {{"shots", "red"},
                                                                       {"shots", "blue"},
                                                                       {"pass_catch", "red"},
                                                                       {"pass_catch", "blue"},
                                                                       {"pass_near", "red"},
                                                                       {"pass_near", "blue"}});
  md << "\n## Figure 2: ball position (share of play, red's frame: red's own goal left)\n\n| set |";
  for (int i = 1; i <= 10; ++i) md << " " << i << " |";
  md << "\n| --- |";
  for (int i = 1; i <= 10; ++i) md << " --- |";
  md << "\n";
  for (const Condition& c : kConditions) {
    md << "| " << c.name << " |";
    for (const json& v : ours[c.name]["ball_bins"]) md << " " << (v.is_number() ? v.get<double>() : 0.0) << " |";
    md << "\n";
  }
  md << "\nThe paper shows Figure 2 as pictures only: in the control games the ball spent most of the match in the "
        "midfield (bins 4-7 here); with red offensive blue reached red's goal area more often; with red holding, "
        "blue had slightly more of the ball in red's half.\n\n![Figure 2](figure2.png)\n\n"
     << "Each set's full series (every metric, every match) is in its folder: control/, offensive/, hold/.\n";
  return md.str();
}

void writeFigure(const json& ours, const fs::path& path) {
  std::vector<evaluation::BarChart> panels;
  for (const Condition& c : kConditions) {
    evaluation::BarChart chart;
    chart.title = std::string("Figure 2 (") + c.name + "): ball position, red's frame, red's own goal left";
    for (int i = 1; i <= 10; ++i) chart.labels.push_back(std::to_string(i));
    std::vector<double> values;
    for (const json& v : ours[c.name]["ball_bins"]) values.push_back(v.is_number() ? v.get<double>() : 0.0);
    chart.series.push_back({std::string("red ") + c.red + " vs blue sweeper", {60, 60, 200}, values, {}});
    chart.yMax = 0.5;
    panels.push_back(chart);
  }
  evaluation::writeBarCharts(path.string(), panels);
}

std::string describe(const Options& o) {
  std::ostringstream m;
  m << o.minutes;
  return tools::commandLine({"trot", "experiment", "strategies", "--team", o.team, "--games", std::to_string(o.games),
                             "--minutes", m.str(), "--seed", std::to_string(o.seed), "--engine", o.engine.engine,
                             "--out", o.out});
}

int run(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path out = fs::absolute(o.out).lexically_normal();
  const fs::path teams = out / "teams";
  fs::create_directories(teams);
  const std::string base = baseFolder(o.team, teams);
  std::vector<tools::SeriesPlan> plans;
  for (const Condition& c : kConditions) {
    evaluation::SeriesSetup setup;
    setup.teamA = strategyFolder(base, teams, c.red);
    setup.teamB = strategyFolder(base, teams, "sweeper");
    setup.matches = o.games;
    setup.minutes = o.minutes;
    setup.seed = o.seed;  // the same seeds in every set
    setup.stationaryKeepers = true;
    plans.push_back(tools::planSeries(setup, out / c.name, o.threads));
  }
  const auto engine = tools::makeEngine(o.engine, out);
  const auto results = tools::runPlans({&plans[0], &plans[1], &plans[2]}, *engine);
  const std::string command = describe(o);
  json ours = json::object();
  for (std::size_t i = 0; i < plans.size(); ++i)
    ours[kConditions[i].name] = conditionTables(tools::finishSeries(plans[i], results[i], command));
  std::ofstream(out / "tables.json") << json{{"ours", ours}, {"paper", kPaper}}.dump(2) << "\n";
  std::ofstream(out / "tables.md") << markdown(ours, o, command);
  std::ofstream(out / "command.txt") << command << "\n";
  writeFigure(ours, out / "figure2.png");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  tools::writeRunJson(out, o.engine, wall, results);
  std::cout << "tables: " << (out / "tables.md").string() << std::endl;
  std::string failures;
  for (const auto& r : results) failures += series::failureReport(r);
  if (failures.empty()) return 0;
  std::cerr << failures;
  return 1;
}

void setup(CLI::App& root) {
  auto& group = trot::tools::subcommandGroup(root, "experiment", "experiments that produce the READMEs' figures");
  auto* cmd = group.add_subcommand(
      "strategies",
      "NUbots 2006 section 4: sweeper, offensive and hold strategies with stationary keepers (Tables 1-3, "
      "Figure 2)");
  auto o = std::make_shared<Options>();
  cmd->add_option("--team", o->team, "the Lua team both sides play: lua, baseline, rev:REV or a folder");
  cmd->add_option("--games", o->games, "games per set")->check(CLI::Range(1, 1000));
  cmd->add_option("--minutes", o->minutes, "playing time of each game")->check(CLI::Range(0.05, 60.0));
  cmd->add_option("--seed", o->seed, "seed of the first game of each set");
  cmd->add_option("--threads", o->threads, "threads of each match")->check(CLI::Range(1, 64));
  cmd->add_option("--out", o->out,
                  "output folder (tables.md, tables.json, figure2.png, command.txt, the three series)");
  tools::addEngineOptions(*cmd, o->engine);
  cmd->callback(trot::tools::reportingErrors("trot experiment strategies", [o] { trot::tools::exitCode() = run(*o); }));
}
}  // namespace

TROT_COMMAND("experiment-strategies", setup);
