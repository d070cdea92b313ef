#pragma once
// The built-in referee: runs a game over a World (initial, ready, set, playing, finished; two
// halves; kick-off; goals; ball out with placement; illegal-defender and leaving-the-field
// penalties with penalty time) and acts as the GameController, producing real version-15 packets
// twice a second and reading version-4 return data.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "trot/framework/kickoff_plan.hpp"
#include "trot/protocol/gamecontroller.hpp"
#include "trot/sim/world.hpp"

namespace trot::sim {

struct RefereeOptions {
  double halfSeconds = 60.0;
  double initialSeconds = 1.0;
  double readySeconds = 5.0;   // then robots not in place are placed (manual placement)
  double setSeconds = 2.0;
  double penaltySeconds = 30.0;
  double illegalDefenderSeconds = 1.0;  // grace in the own goal box before the penalty
  std::uint8_t redTeam = 1;
  std::uint8_t blueTeam = 2;
  std::string kickoffPath;  // kick-off placements (data/kickoff/*.yaml); empty: defaultKickoffPath()
};

struct GoalRecord {
  Uniform team = Uniform::Red;  // the team credited
  double timeS = 0.0;           // match time
  int player = 0;               // last toucher (0: unknown)
  bool ownGoal = false;
};

struct PenaltyRecord {
  Uniform team = Uniform::Red;
  int player = 0;
  protocol::gc::Penalty penalty = protocol::gc::Penalty::None;
  double timeS = 0.0;
};

class Referee {
 public:
  Referee(World& world, RefereeOptions options);
  // Advances the game by dt seconds of match time, after the world stepped. True when a new
  // GameController packet is due (read it with packet()).
  bool step(double dt);
  const std::array<std::uint8_t, protocol::gc::kDataSize>& packet() const { return bytes_; }
  void receiveReturn(const std::uint8_t* bytes, std::size_t size);
  // Takes robot `robot` out for the rest of the match (its firmware went silent or left); the
  // GameController shows it as picked up.
  void withdraw(int robot);

  protocol::gc::State state() const { return data_.state; }
  bool finished() const { return data_.state == protocol::gc::State::Finished; }
  bool firstHalf() const { return data_.firstHalf != 0; }
  int score(Uniform team) const { return data_.teams[team == Uniform::Red ? 0 : 1].score; }
  double matchTime() const { return matchTime_; }
  double secsRemaining() const { return halfRemaining_; }
  const std::vector<GoalRecord>& goals() const { return goals_; }
  const std::vector<PenaltyRecord>& penalties() const { return penalties_; }
  int ballOuts() const { return ballOuts_; }
  std::uint64_t returnsAccepted() const { return returnsAccepted_; }
  std::uint64_t returnsDropped() const { return returnsDropped_; }
  std::uint8_t teamNumber(Uniform team) const { return team == Uniform::Red ? options_.redTeam : options_.blueTeam; }
  // Kick-off positions: where robot `player` of `team` stands for a kick-off (field frame), from
  // the plan's team-frame slot turned to the team's side (protocol::gc::ownGoalSign).
  static void kickoffPose(const KickoffPlan& plan, Uniform team, int player, bool kicking, double& x, double& y,
                          double& theta);
  // The same from the default plan (defaultKickoffPath(), read once and checked against `field`
  // at the first call).
  static void kickoffPose(const FieldModel& field, Uniform team, int player, bool kicking, double& x, double& y,
                          double& theta);
  const KickoffPlan& kickoffPlan() const { return plan_; }

 private:
  void setState(protocol::gc::State state);
  void placeForKickoff();
  void checkBall();
  void checkPenalties(double dt);
  void releasePenalties();
  void encode();
  protocol::gc::RobotInfo& info(const SimRobot& robot);

  World& world_;
  RefereeOptions options_;
  KickoffPlan plan_;
  protocol::gc::Data data_{};
  std::array<std::uint8_t, protocol::gc::kDataSize> bytes_{};
  double stateTime_ = 0.0;
  double matchTime_ = 0.0;
  double halfRemaining_ = 0.0;
  double sinceBroadcast_ = 1e9;
  Uniform kickingTeam_ = Uniform::Red;
  std::array<double, kMaxSceneRobots> inGoalBox_{};
  std::array<double, kMaxSceneRobots> penaltyLeft_{};
  std::vector<GoalRecord> goals_;
  std::vector<PenaltyRecord> penalties_;
  int ballOuts_ = 0;
  std::uint64_t returnsAccepted_ = 0;
  std::uint64_t returnsDropped_ = 0;
};

}  // namespace trot::sim
