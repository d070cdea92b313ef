#pragma once
// Every metric of a match, per team (summary.json "metrics"): goals and own goals, shots on and
// off target, the NUbots pass counts, CMDragons' offense and attack ratios, the ball-position
// histogram (thirds and NUbots' ten bins), dead-ball time, ball-outs, penalties by kind, team
// messages, possession. Fed one Frame a step; what only the referee knows comes in at the end.
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "trot/evaluation/ball_outs.hpp"
#include "trot/evaluation/ball_zones.hpp"
#include "trot/evaluation/dead_ball.hpp"
#include "trot/evaluation/kicks.hpp"
#include "trot/evaluation/possession.hpp"

namespace trot::evaluation {

struct MetricOptions {
  KickOptions kicks;
  double deadBallMinS = 5.0;
  double deadBallStillMm = 50.0;
  double crowdMm = 500.0;
};

struct GoalFact {
  int team = 0;  // credited
  bool ownGoal = false;
};

struct PenaltyFact {
  int team = 0;
  std::string kind;
};

// What the referee records itself.
struct RefereeFacts {
  std::vector<GoalFact> goals;
  std::vector<PenaltyFact> penalties;
  std::array<std::optional<std::uint64_t>, kTeams> teamMessages{};  // empty: not counted
};

class MatchMetrics {
 public:
  MatchMetrics(Geometry geometry, MetricOptions options);
  void add(const Frame& frame);
  void finish();
  nlohmann::json json(const RefereeFacts& facts) const;

  const KickTracker& kicks() const { return kicks_; }
  const BallZones& zones() const { return zones_; }
  const Possession& possession() const { return possession_; }
  const DeadBall& deadBall() const { return deadBall_; }
  const BallOuts& ballOuts() const { return ballOuts_; }

 private:
  nlohmann::json teamJson(int team, const RefereeFacts& facts) const;

  KickTracker kicks_;
  BallZones zones_;
  Possession possession_;
  DeadBall deadBall_;
  BallOuts ballOuts_;
};

// x rounded to `digits` decimals (figures in JSON stay readable and compare exactly).
double rounded(double x, int digits);

}  // namespace trot::evaluation
