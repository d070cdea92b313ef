#include "trot/evaluation/series_report.hpp"

#include <cstdio>
#include <sstream>

#include "trot/evaluation/bar_chart.hpp"
#include "trot/evaluation/series_summary.hpp"

namespace trot::evaluation {
namespace {
using json = nlohmann::json;

std::string fixed(double v, int digits) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

std::string teamLabel(const json& team) {
  std::string label = team["spec"].get<std::string>();
  if (team["revision"].is_string() && label.rfind("rev:", 0) != 0)
    label += " (" + team["revision"].get<std::string>() + ")";
  return label;
}

std::vector<double> numbers(const json& array) {
  std::vector<double> out;
  for (const json& v : array) out.push_back(v.is_number() ? v.get<double>() : 0.0);
  return out;
}

void resultsSection(std::ostringstream& md, const json& s) {
  const json& r = s["results"]["A"];
  md << "## Results\n\n"
     << "| | wins | draws | losses | goals | margin |\n| --- | --- | --- | --- | --- | --- |\n"
     << "| A | " << r["wins"] << " | " << r["draws"] << " | " << r["losses"] << " | "
     << meanSd(s["aggregates"]["A"]["goals"]) << " | " << meanSd(s["margin"]) << " |\n"
     << "| B | " << r["losses"] << " | " << r["draws"] << " | " << r["wins"] << " | "
     << meanSd(s["aggregates"]["B"]["goals"]) << " | |\n\n";
  if (!s["failed"].empty()) md << "Failed matches (not counted): " << s["failed"].dump() << "\n\n";
}

void metricsSection(std::ostringstream& md, const json& s) {
  md << "## Metrics per match (mean ± sd over the matches)\n\n| metric | A | B |\n| --- | --- | --- |\n";
  for (const std::string& name : seriesMetricNames())
    md << "| " << name << " | " << meanSd(s["aggregates"]["A"][name]) << " | " << meanSd(s["aggregates"]["B"][name])
       << " |\n";
  const json& pa = s["pooled"]["A"];
  const json& pb = s["pooled"]["B"];
  md << "| offense_ratio, pooled | " << pa["offense_ratio"].dump() << " | " << pb["offense_ratio"].dump() << " |\n"
     << "| attack_ratio, pooled | " << pa["attack_ratio"].dump() << " | " << pb["attack_ratio"].dump() << " |\n\n";
}

void ballSection(std::ostringstream& md, const json& s) {
  md << "## Ball position (share of playing time, A's frame: A's own goal line at bin 1)\n\n| |";
  const json& bins = s["aggregates"]["A"]["ball_bins"]["mean"];
  for (std::size_t i = 0; i < bins.size(); ++i) md << " " << i + 1 << " |";
  md << "\n| --- |";
  for (std::size_t i = 0; i < bins.size(); ++i) md << " --- |";
  md << "\n| A |";
  for (const json& v : bins) md << " " << (v.is_number() ? fixed(v.get<double>(), 3) : "-") << " |";
  const json& thirds = s["aggregates"]["A"]["ball_thirds"]["mean"];
  md << "\n\nThirds (A's own, middle, B's own): ";
  for (const json& v : thirds) md << (v.is_number() ? fixed(v.get<double>(), 3) : "-") << " ";
  md << "\n\n![ball position](ball_position.png)\n\n";
}

void matchesSection(std::ostringstream& md, const json& s) {
  md << "## Matches\n\n| # | seed | A plays | score A:B | shots A:B | possession A:B | dead ball s |\n"
     << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const json& m : s["match_list"])
    md << "| " << m["index"].get<int>() + 1 << " | " << m["seed"] << " | " << m["a_colour"].get<std::string>() << " | "
       << m["score"]["A"] << ":" << m["score"]["B"] << " | " << m["A"]["shots"] << ":" << m["B"]["shots"] << " | "
       << m["A"]["possession"] << ":" << m["B"]["possession"] << " | " << m["dead_ball_s"] << " |\n";
  md << "\n![goals per match](goals.png)\n";
}

// The share of team messages the simulator dropped, when a series dropped any.
std::string lossNote(const json& s) {
  const double loss = s.value("team_loss", 0.0);
  return loss > 0.0 ? "; team messages lost: " + fixed(loss * 100.0, 0) + " %" : "";
}
}  // namespace

std::string meanSd(const json& stats, int digits) {
  if (!stats.contains("mean") || !stats["mean"].is_number()) return "-";
  return fixed(stats["mean"].get<double>(), digits) + " ± " + fixed(stats["sd"].get<double>(), digits);
}

std::string seriesMarkdown(const json& s, const std::string& command) {
  std::ostringstream md;
  md << "# Series: A " << teamLabel(s["teams"]["A"]) << " against B " << teamLabel(s["teams"]["B"]) << "\n\n"
     << s["played"] << " of " << s["matches"] << " matches of " << s["minutes"] << " minutes, seeds " << s["seed"]
     << " on; A plays " << (s["alternate_colours"].get<bool>() ? "red and blue in turn" : "red")
     << (s["stationary_keepers"].get<bool>() ? "; stationary goalkeepers" : "") << lossNote(s) << ".\n\n"
     << "    " << command << "\n\n";
  resultsSection(md, s);
  metricsSection(md, s);
  ballSection(md, s);
  matchesSection(md, s);
  return md.str();
}

void writeSeriesPlots(const json& s, const std::filesystem::path& dir) {
  BarChart ball;
  ball.title = "ball position, share of play (A's own goal left): A " + teamLabel(s["teams"]["A"]);
  for (int i = 1; i <= 10; ++i) ball.labels.push_back(std::to_string(i));
  ball.series.push_back({"A",
                         {60, 60, 200},
                         numbers(s["aggregates"]["A"]["ball_bins"]["mean"]),
                         numbers(s["aggregates"]["A"]["ball_bins"]["sd"])});
  writeBarCharts((dir / "ball_position.png").string(), {ball});
  BarChart goals;
  goals.title = "goals per match: A " + teamLabel(s["teams"]["A"]) + ", B " + teamLabel(s["teams"]["B"]);
  BarSeries a{"A", {60, 60, 200}, {}, {}}, b{"B", {200, 120, 40}, {}, {}};
  for (const json& m : s["match_list"]) {
    goals.labels.push_back(std::to_string(m["index"].get<int>() + 1));
    a.values.push_back(m["score"]["A"].get<double>());
    b.values.push_back(m["score"]["B"].get<double>());
  }
  goals.series = {a, b};
  writeBarCharts((dir / "goals.png").string(), {goals});
}

}  // namespace trot::evaluation
