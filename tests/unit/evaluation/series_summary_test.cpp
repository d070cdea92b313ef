// A series summed up from hand-made match summaries: each match seen from A's and B's side
// whatever colours they played, wins/draws/losses, means with sample standard deviations (as
// NUbots' tables), the margin, the pooled CMDragons ratios, and failed matches left out.
#include "trot/evaluation/series_summary.hpp"

#include <gtest/gtest.h>

#include "trot/evaluation/series_report.hpp"

namespace trot::evaluation {
namespace {
using json = nlohmann::json;

json teamMetrics(int goals, int shots, double ownHalf, double opponentHalf) {
  json m = {{"goals", goals},
            {"shots", shots},
            {"own_goals", 0},
            {"possession", 0.25},
            {"attack_ratio", nullptr},
            {"ball_own_half_s", ownHalf},
            {"ball_opponent_half_s", opponentHalf},
            {"ball_outs", {{"total", 2}}},
            {"penalties", {{"illegal_position", 1}, {"leaving_the_field", 2}}},
            {"ball_bins", json::array({0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5})},
            {"ball_thirds", json::array({0.5, 0.0, 0.5})}};
  return m;
}

json summary(int red, int blue, int redShots, int blueShots) {
  return {{"score", {{"red", red}, {"blue", blue}}},
          {"metrics",
           {{"red", teamMetrics(red, redShots, 100.0, 50.0)},
            {"blue", teamMetrics(blue, blueShots, 50.0, 100.0)},
            {"dead_ball", {{"total_s", 7.5}}}}},
          {"localization", {{"red", {{"mean_mm", 40.0}}}, {"blue", {{"mean_mm", 60.0}}}}}};
}

TEST(SeriesSummary, MatchesFromEachTeamsSideAndTheirMeansAndDeviations) {
  SeriesSetup setup;
  setup.teamA = "lua";
  setup.teamB = "chaser";
  setup.matches = 4;
  setup.minutes = 5;
  setup.seed = 7;
  setup.alternateColours = true;
  // A is red in matches 0 and 2, blue in 1 (and 3, which failed).
  std::vector<MatchOutcome> outcomes{
      {0, true, summary(2, 0, 3, 1)}, {1, true, summary(1, 1, 2, 2)}, {2, true, summary(0, 1, 1, 4)}, {3, false, {}}};
  const json s = seriesJson(setup, outcomes);
  EXPECT_EQ(s["played"], 3);
  EXPECT_EQ(s["failed"], json::array({3}));
  EXPECT_EQ(s["results"]["A"]["wins"], 1);
  EXPECT_EQ(s["results"]["A"]["draws"], 1);
  EXPECT_EQ(s["results"]["A"]["losses"], 1);
  EXPECT_EQ(s["results"]["B"]["wins"], 1);
  const json& list = s["match_list"];
  EXPECT_EQ(list[1]["a_colour"], "blue");
  EXPECT_EQ(list[1]["seed"], 8);
  // A's goals: 2, 1 (as blue), 0: mean 1, sd 1.
  EXPECT_DOUBLE_EQ(s["aggregates"]["A"]["goals"]["mean"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(s["aggregates"]["A"]["goals"]["sd"].get<double>(), 1.0);
  EXPECT_EQ(s["aggregates"]["A"]["goals"]["n"], 3);
  // The margins 2, 0, 1: mean 1, sd 1.
  EXPECT_DOUBLE_EQ(s["margin"]["mean"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(s["margin"]["sd"].get<double>(), 1.0);
  // Penalties and ball-outs as totals; null metrics have no values.
  EXPECT_DOUBLE_EQ(s["aggregates"]["A"]["penalties"]["mean"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(s["aggregates"]["B"]["ball_outs"]["mean"].get<double>(), 2.0);
  EXPECT_EQ(s["aggregates"]["A"]["attack_ratio"]["n"], 0);
  // A's localisation: 40 as red (twice), 60 as blue.
  EXPECT_NEAR(s["aggregates"]["A"]["localization_mean_mm"]["mean"].get<double>(), 140.0 / 3.0, 1e-4);
  // Pooled offense for A: red 50/100 twice, blue 100/50 once: 200 / 250.
  EXPECT_DOUBLE_EQ(s["pooled"]["A"]["offense_ratio"].get<double>(), 0.8);
  // Pooled attack for A: shots 3 + 2 + 1 = 6 against 1 + 2 + 4 = 7.
  EXPECT_DOUBLE_EQ(s["pooled"]["A"]["attack_ratio"].get<double>(), 0.857);
  EXPECT_DOUBLE_EQ(s["aggregates"]["A"]["ball_bins"]["mean"][9].get<double>(), 0.5);
}

TEST(SeriesSummary, TheShareOfTeamMessagesLostIsRecordedAndNamed) {
  SeriesSetup setup;
  setup.teamA = "lua";
  setup.teamB = "chaser";
  setup.matches = 1;
  setup.minutes = 5;
  const std::vector<MatchOutcome> outcomes{{0, true, summary(1, 0, 2, 1)}};
  const json plain = seriesJson(setup, outcomes);
  EXPECT_EQ(plain["team_loss"].get<double>(), 0.0);
  EXPECT_EQ(seriesMarkdown(plain, "trot series").find("messages lost"), std::string::npos);
  setup.teamLoss = 1.0;
  const json lossy = seriesJson(setup, outcomes);
  EXPECT_EQ(lossy["team_loss"].get<double>(), 1.0);
  EXPECT_NE(seriesMarkdown(lossy, "trot series").find("team messages lost: 100 %"), std::string::npos);
}

TEST(SeriesSummary, OneValueHasNoSpreadAndNoneHasNoMean) {
  EXPECT_DOUBLE_EQ(statsJson({3.0})["sd"].get<double>(), 0.0);
  EXPECT_TRUE(statsJson({})["mean"].is_null());
  // NUbots' Table 3: one pass in ten games is 0.1 +- 0.316.
  EXPECT_NEAR(statsJson({1, 0, 0, 0, 0, 0, 0, 0, 0, 0})["sd"].get<double>(), 0.3162, 1e-4);
}

}  // namespace
}  // namespace trot::evaluation
