#pragma once
// A series of matches summed up (series.json): every match from team A's and team B's side
// (whichever colour each played), and the aggregates: A's wins, draws and losses, each metric's
// mean and sample standard deviation over the matches (as in the NUbots tables), the goal margin,
// CMDragons' ratios pooled over the series, and the mean ball-position histogram. Only what the
// matches' seeds decide goes in, so a series gives the same file on any engine.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace trot::evaluation {

struct SeriesSetup {
  std::string teamA, teamB;          // team specs (teams.hpp); A plays red in the first match
  std::string revisionA, revisionB;  // the revision a baseline or rev: team resolved to, else empty
  int matches = 0;
  double minutes = 0.0;
  std::uint64_t seed = 1;  // match i has seed + i
  bool alternateColours = false;
  bool stationaryKeepers = false;
  double teamLoss = 0.0;          // fraction of team messages the simulator drops
  std::vector<std::string> sets;  // --set KEY=VALUE
  bool aIsRed(int match) const { return !alternateColours || match % 2 == 0; }
  std::uint64_t seedOf(int match) const { return seed + static_cast<std::uint64_t>(match); }
};

struct MatchOutcome {
  int index = 0;
  bool ok = false;         // the match ran and left its summary
  nlohmann::json summary;  // its summary.json
};

// The scalar metrics a series averages, in table order.
const std::vector<std::string>& seriesMetricNames();

nlohmann::json seriesJson(const SeriesSetup& setup, const std::vector<MatchOutcome>& outcomes);

// mean, sd (n - 1), n over the values (an empty list gives n = 0 and nulls).
nlohmann::json statsJson(const std::vector<double>& values);

}  // namespace trot::evaluation
