// `trot experiment trap-states`: the states the trap learner decided in on the rail (episodes.csv of
// `trot experiment trap`) beside those of matches (trap_decisions.csv and trap_attempts.csv of
// `trot match` or `trot series` with behavior.trap.in_play), and what the failed attempts failed
// of: states.png (the states at the trap, as seen and as true, and every decision seen in play)
// and states.json (their spread, the robots' belief against the truth, the causes).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "csv_table.hpp"
#include "trap_state_panel.hpp"
#include "trot/evaluation/line_chart.hpp"

namespace {

namespace fs = std::filesystem;
using trot::evaluation::LinePanel;
using trot::tools::trap::statePanel;
using trot::evaluation::Marker;

using Table = trot::tools::CsvTable;
using trot::tools::readCsvTable;

struct State {
  double x = 0.0, dx = 0.0, trueX = 0.0, trueDx = 0.0;
  std::string outcome;  // rail: held, failed, collision...; match: the attempt's cause
};

struct Source {
  std::vector<State> traps;      // the state of each trap decision
  std::vector<State> decisions;  // every decision (matches only)
  std::map<std::string, int> causes;
  int attempts = 0, arrivals = 0, notHandedOver = 0;
};

Source readRail(const std::string& path) {
  const Table t = readCsvTable(path);
  const int phase = t.column("phase"), outcome = t.column("outcome"), x = t.column("x"), dx = t.column("dx"),
            trueX = t.column("true_x");
  Source s;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.text(r, phase) != "1") continue;
    s.traps.push_back({t.number(r, x), t.number(r, dx), t.number(r, trueX), 0.0, t.text(r, outcome)});
    ++s.causes[t.text(r, outcome)];
    ++s.attempts;
  }
  return s;
}

// One match folder: its attempts, decisions and the red team's arrivals from summary.json.
void readMatch(const fs::path& dir, Source& s) {
  const Table a = readCsvTable((dir / "trap_attempts.csv").string());
  const Table d = readCsvTable((dir / "trap_decisions.csv").string());
  const int cause = a.column("cause");
  std::vector<std::string> causeOf;
  for (std::size_t r = 0; r < a.rows.size(); ++r) {
    causeOf.push_back(a.text(r, cause));
    ++s.causes[a.text(r, cause)];
    ++s.attempts;
  }
  const int attempt = d.column("attempt"), x = d.column("x_mm"), dx = d.column("dx_mm"), tx = d.column("true_x_mm"),
            tdx = d.column("true_dx_mm"), trap = d.column("trap"), seen = d.column("seen");
  for (std::size_t r = 0; r < d.rows.size(); ++r) {
    const auto i = static_cast<std::size_t>(d.number(r, attempt));
    if (i >= causeOf.size())
      throw std::runtime_error(d.path + ":" + std::to_string(r + 2) + ": attempt " + std::to_string(i) +
                               " is not in trap_attempts.csv");
    const State st{d.number(r, x), d.number(r, dx), d.number(r, tx), d.number(r, tdx), causeOf[i]};
    if (d.text(r, seen) == "1") s.decisions.push_back(st);
    if (d.text(r, trap) == "1") s.traps.push_back(st);
  }
  std::ifstream in(dir / "summary.json");
  if (!in) return;
  const auto j = nlohmann::json::parse(in);
  if (!j.contains("trap_attempts")) return;
  s.arrivals += j["trap_attempts"]["red"]["arrivals"].get<int>();
  s.notHandedOver += j["trap_attempts"]["red"]["not_handed_over"].get<int>();
}

Source readMatches(const std::vector<std::string>& dirs) {
  Source s;
  for (const auto& d : dirs) {
    std::vector<fs::path> found;
    for (const auto& e : fs::recursive_directory_iterator(d))
      if (e.path().filename() == "trap_attempts.csv") found.push_back(e.path().parent_path());
    if (found.empty()) throw std::runtime_error(d + ": no trap_attempts.csv (a match with behavior.trap.in_play?)");
    std::sort(found.begin(), found.end());
    for (const auto& f : found) readMatch(f, s);
  }
  return s;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)))];
}

nlohmann::json spread(const std::vector<double>& v) {
  return {{"n", v.size()}, {"q10", quantile(v, 0.1)}, {"median", quantile(v, 0.5)}, {"q90", quantile(v, 0.9)}};
}

// The fraction of states whose 100 mm x 20 mm cell holds no state of `reference`.
double outside(const std::vector<State>& states, const std::vector<State>& reference) {
  if (states.empty()) return 0.0;
  auto cell = [](const State& s) {
    return std::pair{static_cast<int>(std::floor(s.x / 100.0)), static_cast<int>(std::floor(s.dx / 20.0))};
  };
  std::vector<std::pair<int, int>> cells;
  for (const auto& r : reference) cells.push_back(cell(r));
  std::sort(cells.begin(), cells.end());
  int n = 0;
  for (const auto& s : states) n += std::binary_search(cells.begin(), cells.end(), cell(s)) ? 0 : 1;
  return static_cast<double>(n) / static_cast<double>(states.size());
}

nlohmann::json statesJson(const Source& s, bool withDx) {
  std::vector<double> x, dx, ex, edx;
  for (const auto& t : s.traps) {
    x.push_back(t.x);
    dx.push_back(t.dx);
    ex.push_back(std::abs(t.x - t.trueX));
  }
  for (const auto& d : s.decisions) edx.push_back(std::abs(d.dx - d.trueDx));
  nlohmann::json j = {{"attempts", s.attempts},
                      {"causes", s.causes},
                      {"trap_x_mm", spread(x)},
                      {"trap_dx_mm", spread(dx)},
                      {"trap_x_error_mm", spread(ex)}};
  if (withDx) {
    std::vector<double> all;
    for (const auto& d : s.decisions) all.push_back(std::abs(d.x - d.trueX));
    j["decision_x_error_mm"] = spread(all);
    j["decision_dx_error_mm"] = spread(edx);
    j["arrivals"] = s.arrivals;
    j["not_handed_over"] = s.notHandedOver;
  }
  return j;
}

Marker railMarker(const std::string& outcome) {
  if (outcome == "held") return Marker::Circle;
  if (outcome == "failed") return Marker::Cross;
  return Marker::Triangle;
}

Marker matchMarker(const std::string& cause) {
  if (cause == "caught" || cause == "psd_missed") return Marker::Circle;
  if (cause == "too_early" || cause == "too_late") return Marker::Cross;
  return Marker::Triangle;
}

void figure(const std::string& path, const Source& rail, const Source& match) {
  std::vector<LinePanel> panels;
  LinePanel a = statePanel("rail: the trap's state (" + std::to_string(rail.traps.size()) + ")");
  a.markerNames = {"held", "failed trap", "collision / stopped"};
  for (const auto& t : rail.traps) a.points.push_back({t.x, t.dx, railMarker(t.outcome)});
  LinePanel b = statePanel("match: the trap's state as seen (" + std::to_string(match.traps.size()) + ")");
  b.markerNames = {"held (caught or PSD missed)", "too early / late", "off axis / other"};
  for (const auto& t : match.traps) b.points.push_back({t.x, t.dx, matchMarker(t.outcome)});
  LinePanel c = statePanel("match: the same traps, true state");
  c.markerNames = b.markerNames;
  for (const auto& t : match.traps) c.points.push_back({t.trueX, t.trueDx, matchMarker(t.outcome)});
  LinePanel d = statePanel("match: every decision as seen (" + std::to_string(match.decisions.size()) + ")");
  d.markerNames = b.markerNames;
  for (const auto& t : match.decisions) d.points.push_back({t.x, t.dx, matchMarker(t.outcome)});
  panels = {a, b, c, d};
  trot::evaluation::writeLinePanels(path, panels, 2);
}

struct Options {
  std::string rail;
  std::vector<std::string> matches;
  std::string out;
};

void run(const Options& o) {
  fs::create_directories(o.out);
  const Source rail = readRail(o.rail);
  const Source match = readMatches(o.matches);
  figure(o.out + "/states.png", rail, match);
  nlohmann::json j = {{"rail", statesJson(rail, false)},
                      {"match", statesJson(match, true)},
                      {"match_traps_outside_rail", outside(match.traps, rail.traps)},
                      {"match_decisions_outside_rail", outside(match.decisions, rail.traps)}};
  std::ofstream(o.out + "/states.json") << j.dump(1) << "\n";
  std::cout << j.dump(1) << "\n";
}

void setup(CLI::App& root) {
  auto o = std::make_shared<Options>();
  auto& group = trot::tools::subcommandGroup(root, "experiment", "experiments that produce the READMEs' figures");
  auto* cmd = group.add_subcommand("trap-states",
                                   "the trap learner's states on the rail against in matches, and "
                                   "why the matches' attempts failed");
  cmd->add_option("--rail", o->rail, "episodes.csv of `trot experiment trap`")->required()->check(CLI::ExistingFile);
  cmd->add_option("--matches", o->matches,
                  "a `trot match` or `trot series` output folder with trap_attempts.csv (repeatable)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", o->out, "folder for states.png and states.json")->required();
  cmd->callback(trot::tools::reportingErrors("trot experiment trap-states", [o] { run(*o); }));
}

}  // namespace

TROT_COMMAND("experiment-trap-states", setup);
