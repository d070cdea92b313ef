#include "trot/evaluation/series_summary.hpp"

#include <cmath>

#include "trot/evaluation/match_metrics.hpp"

namespace trot::evaluation {
namespace {
using json = nlohmann::json;

// One team's figures of one match: its metrics' scalars, ball-outs and penalties as totals, and
// its robots' self-localisation.
json teamFigures(const json& summary, const std::string& colour) {
  const json& m = summary.at("metrics").at(colour);
  json out = json::object();
  for (const std::string& name : seriesMetricNames()) {
    if (m.contains(name) && (m[name].is_number() || m[name].is_null())) out[name] = m[name];
  }
  out["ball_outs"] = m.at("ball_outs").at("total");
  int penalties = 0;
  for (const auto& [kind, count] : m.at("penalties").items()) penalties += count.get<int>();
  out["penalties"] = penalties;
  const json& loc = summary.value("localization", json::object());
  out["localization_mean_mm"] = loc.contains(colour) ? loc[colour].value("mean_mm", json(nullptr)) : json(nullptr);
  out["ball_bins"] = m.at("ball_bins");
  out["ball_thirds"] = m.at("ball_thirds");
  return out;
}

const char* resultOf(int a, int b) { return a > b ? "win" : a < b ? "loss" : "draw"; }

json matchEntry(const SeriesSetup& setup, const MatchOutcome& o) {
  const bool aRed = setup.aIsRed(o.index);
  const std::string colourA = aRed ? "red" : "blue", colourB = aRed ? "blue" : "red";
  const json& score = o.summary.at("score");
  const int a = score.at(colourA), b = score.at(colourB);
  return {{"index", o.index},
          {"seed", setup.seedOf(o.index)},
          {"a_colour", colourA},
          {"score", {{"A", a}, {"B", b}}},
          {"result", resultOf(a, b)},
          {"dead_ball_s", o.summary.at("metrics").at("dead_ball").at("total_s")},
          {"A", teamFigures(o.summary, colourA)},
          {"B", teamFigures(o.summary, colourB)}};
}

std::vector<double> column(const json& entries, const std::string& team, const std::string& name) {
  std::vector<double> values;
  for (const json& e : entries)
    if (e[team].contains(name) && e[team][name].is_number()) values.push_back(e[team][name].get<double>());
  return values;
}

json binStats(const json& entries, const std::string& team, const std::string& name) {
  json means = json::array(), sds = json::array();
  const std::size_t bins = entries.empty() ? 0 : entries[0][team][name].size();
  for (std::size_t i = 0; i < bins; ++i) {
    std::vector<double> values;
    for (const json& e : entries) values.push_back(e[team][name][i].get<double>());
    const json s = statsJson(values);
    means.push_back(s["mean"]);
    sds.push_back(s["sd"]);
  }
  return {{"mean", means}, {"sd", sds}};
}

// Pooled over the series: a match with no time in its own half or no shot against still counts.
json pooledRatios(const std::vector<MatchOutcome>& outcomes, const SeriesSetup& setup, bool forA) {
  double opponentHalf = 0.0, ownHalf = 0.0, ourShots = 0.0, theirShots = 0.0;
  for (const MatchOutcome& o : outcomes) {
    if (!o.ok) continue;
    const bool red = setup.aIsRed(o.index) == forA;
    const json& us = o.summary["metrics"][red ? "red" : "blue"];
    const json& them = o.summary["metrics"][red ? "blue" : "red"];
    opponentHalf += us["ball_opponent_half_s"].get<double>();
    ownHalf += us["ball_own_half_s"].get<double>();
    ourShots += us["shots"].get<double>();
    theirShots += them["shots"].get<double>();
  }
  return {{"offense_ratio", ownHalf > 0.0 ? json(rounded(opponentHalf / ownHalf, 3)) : json(nullptr)},
          {"attack_ratio", theirShots > 0.0 ? json(rounded(ourShots / theirShots, 3)) : json(nullptr)}};
}

json teamSetup(const std::string& spec, const std::string& revision) {
  return {{"spec", spec}, {"revision", revision.empty() ? json(nullptr) : json(revision)}};
}
}  // namespace

const std::vector<std::string>& seriesMetricNames() {
  static const std::vector<std::string> names{"goals",
                                              "own_goals",
                                              "shots",
                                              "shots_on_target",
                                              "shots_off_target",
                                              "pass_catch",
                                              "pass_near",
                                              "kicks",
                                              "offense_ratio",
                                              "attack_ratio",
                                              "possession",
                                              "nearest_share",
                                              "last_touch_share",
                                              "uncrowded_share",
                                              "ball_outs",
                                              "penalties",
                                              "dead_ball_own_half_s",
                                              "team_messages",
                                              "localization_mean_mm"};
  return names;
}

json statsJson(const std::vector<double>& values) {
  if (values.empty()) return {{"mean", nullptr}, {"sd", nullptr}, {"n", 0}};
  double sum = 0.0;
  for (double v : values) sum += v;
  const double mean = sum / static_cast<double>(values.size());
  double squares = 0.0;
  for (double v : values) squares += (v - mean) * (v - mean);
  const double sd = values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : 0.0;
  return {{"mean", rounded(mean, 4)}, {"sd", rounded(sd, 4)}, {"n", values.size()}};
}

json seriesJson(const SeriesSetup& setup, const std::vector<MatchOutcome>& outcomes) {
  json entries = json::array();
  json failed = json::array();
  int wins = 0, draws = 0, losses = 0;
  std::vector<double> margins, differences;
  for (const MatchOutcome& o : outcomes) {
    if (!o.ok) {
      failed.push_back(o.index);
      continue;
    }
    entries.push_back(matchEntry(setup, o));
    const int a = entries.back()["score"]["A"], b = entries.back()["score"]["B"];
    wins += a > b, draws += a == b, losses += a < b;
    margins.push_back(std::abs(a - b));
    differences.push_back(a - b);
  }
  json aggregates = json::object();
  for (const char* team : {"A", "B"}) {
    json t = json::object();
    for (const std::string& name : seriesMetricNames()) t[name] = statsJson(column(entries, team, name));
    t["ball_bins"] = binStats(entries, team, "ball_bins");
    t["ball_thirds"] = binStats(entries, team, "ball_thirds");
    aggregates[team] = t;
  }
  return {{"teams", {{"A", teamSetup(setup.teamA, setup.revisionA)}, {"B", teamSetup(setup.teamB, setup.revisionB)}}},
          {"matches", setup.matches},
          {"minutes", setup.minutes},
          {"seed", setup.seed},
          {"alternate_colours", setup.alternateColours},
          {"stationary_keepers", setup.stationaryKeepers},
          {"team_loss", setup.teamLoss},
          {"set", setup.sets},
          {"played", entries.size()},
          {"failed", failed},
          {"results",
           {{"A", {{"wins", wins}, {"draws", draws}, {"losses", losses}}},
            {"B", {{"wins", losses}, {"draws", draws}, {"losses", wins}}}}},
          {"margin", statsJson(margins)},
          {"goal_difference", statsJson(differences)},
          {"aggregates", aggregates},
          {"pooled", {{"A", pooledRatios(outcomes, setup, true)}, {"B", pooledRatios(outcomes, setup, false)}}},
          {"match_list", entries}};
}

}  // namespace trot::evaluation
