#include "trot/evaluation/match_metrics.hpp"

#include <cmath>
#include <map>

namespace trot::evaluation {
namespace {
nlohmann::json optionalJson(const std::optional<double>& value, int digits) {
  return value ? nlohmann::json(rounded(*value, digits)) : nlohmann::json(nullptr);
}

template <std::size_t N>
nlohmann::json sharesJson(const std::array<double, N>& shares) {
  nlohmann::json out = nlohmann::json::array();
  for (double s : shares) out.push_back(rounded(s, 4));
  return out;
}

double share(double part, double whole) { return whole > 0.0 ? part / whole : 0.0; }
}  // namespace

double rounded(double x, int digits) {
  const double scale = std::pow(10.0, digits);
  return std::round(x * scale) / scale;
}

MatchMetrics::MatchMetrics(Geometry geometry, MetricOptions options)
    : kicks_(geometry, options.kicks),
      zones_(geometry),
      possession_(options.crowdMm),
      deadBall_(options.deadBallMinS, options.deadBallStillMm),
      ballOuts_(geometry) {}

void MatchMetrics::add(const Frame& frame) {
  kicks_.add(frame);
  zones_.add(frame);
  possession_.add(frame);
  deadBall_.add(frame);
  ballOuts_.add(frame);
}

void MatchMetrics::finish() {
  kicks_.finish();
  deadBall_.finish();
}

nlohmann::json MatchMetrics::teamJson(int team, const RefereeFacts& facts) const {
  int goals = 0, ownGoals = 0;
  for (const GoalFact& g : facts.goals) {
    goals += g.team == team;
    ownGoals += g.ownGoal && g.team != team;  // put into its own goal
  }
  std::map<std::string, int> penalties;
  for (const PenaltyFact& p : facts.penalties)
    if (p.team == team) ++penalties[p.kind];
  const KickCounts& k = kicks_.counts(team);
  const int theirShots = kicks_.counts(other(team)).shots();
  const BallZoneTimes& z = zones_.times(team);
  const PossessionTimes& p = possession_.times(team);
  const double playing = possession_.playingS();
  const BallOutCounts outs = ballOuts_.counts(team);
  const auto messages = facts.teamMessages[static_cast<std::size_t>(team)];
  return {
      {"goals", goals},
      {"own_goals", ownGoals},
      {"kicks", k.kicks},
      {"shots", k.shots()},
      {"shots_on_target", k.shotsOnTarget},
      {"shots_off_target", k.shotsOffTarget},
      {"pass_catch", k.passCatch},
      {"pass_near", k.passNear},
      {"offense_ratio", optionalJson(z.offenseRatio(), 3)},
      {"attack_ratio",
       optionalJson(theirShots > 0 ? std::optional<double>(static_cast<double>(k.shots()) / theirShots) : std::nullopt,
                    3)},
      {"ball_own_half_s", rounded(z.ownHalfS, 2)},
      {"ball_opponent_half_s", rounded(z.opponentHalfS, 2)},
      {"ball_thirds", sharesJson(z.thirdsShare())},
      {"ball_bins", sharesJson(z.binsShare())},
      {"possession", rounded(share(p.possessionS, playing), 4)},
      {"nearest_share", rounded(share(p.nearestS, playing), 4)},
      {"last_touch_share", rounded(share(p.lastTouchS, playing), 4)},
      {"uncrowded_share", rounded(share(p.uncrowdedS, playing), 4)},
      {"dead_ball_own_half_s", rounded(deadBall_.inOwnHalfS(team), 2)},
      {"ball_outs",
       {{"total", outs.total},
        {"side_line", outs.sideLine},
        {"own_end_line", outs.ownEndLine},
        {"opponent_end_line", outs.opponentEndLine}}},
      {"penalties", penalties},
      {"team_messages", messages ? nlohmann::json(*messages) : nlohmann::json(nullptr)},
  };
}

nlohmann::json MatchMetrics::json(const RefereeFacts& facts) const {
  nlohmann::json spells = nlohmann::json::array();
  for (const DeadBallSpell& s : deadBall_.spells())
    spells.push_back({{"start_s", rounded(s.startMatchTime, 2)},
                      {"duration_s", rounded(s.durationS, 2)},
                      {"x", std::round(s.x)},
                      {"y", std::round(s.y)}});
  nlohmann::json outs = nlohmann::json::array();
  for (const BallOut& o : ballOuts_.outs())
    outs.push_back({{"match_clock", rounded(o.matchTime, 2)},
                    {"team", o.team < 0 ? "nobody" : teamName(o.team)},
                    {"player", o.player},
                    {"x", std::round(o.x)},
                    {"y", std::round(o.y)},
                    {"line", outLineName(o.line)}});
  nlohmann::json shots = nlohmann::json::array();
  for (const Shot& s : kicks_.shots())
    shots.push_back({{"match_clock", rounded(s.matchTime, 2)},
                     {"team", teamName(s.team)},
                     {"player", s.player},
                     {"x", std::round(s.x)},
                     {"y", std::round(s.y)},
                     {"cross_y", std::round(s.crossY)},
                     {"on_target", s.onTarget}});
  return {{"red", teamJson(0, facts)},
          {"blue", teamJson(1, facts)},
          {"playing_s", rounded(possession_.playingS(), 2)},
          {"dead_ball", {{"total_s", rounded(deadBall_.totalS(), 2)}, {"spells", spells}}},
          {"ball_outs_by_nobody", ballOuts_.byNobody()},
          {"ball_out_list", outs},
          {"shot_list", shots}};
}

}  // namespace trot::evaluation
