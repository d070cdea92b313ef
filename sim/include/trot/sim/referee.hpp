#pragma once
// The built-in referee: runs a game over a World (initial, ready, set, playing, finished; two
// halves; kick-off; goals; ball out with placement; illegal-defender, leaving-the-field and
// illegal-motion-in-set penalties with penalty time) and acts as the GameController as the real
// one does: version-15 packets twice a second, the referee's whistle ending Set with the packets
// saying Set for 15 s more (robots are to start on the whistle), the teams changing ends at half
// time with their order in the packet swapped and their colours kept, and each team's message
// budget counted, a team that exceeds it losing its goals.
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
  double whistleToPlayingSeconds = 15.0;  // the whistle ends Set; the packets say Playing this much later
  double illegalMotionSeconds = 15.0;     // penalty time for moving in Set before the whistle
  double setMotionToleranceMm = 100.0;    // what counts as moving in Set (after the first half second)
  std::uint16_t messageBudget = 1200;     // team messages a team may send in a game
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
  // The ball is in play: Playing, or Set after the whistle (the packets still say Set).
  bool inPlay() const { return data_.state == protocol::gc::State::Playing || (data_.state == protocol::gc::State::Set && whistled_); }
  bool firstHalf() const { return data_.firstHalf != 0; }
  int score(Uniform team) const { return data_.teams[indexOf(team)].score; }
  // The side a team defends now: -1 the goal at -x (sky-blue), +1 the goal at +x (yellow).
  double ownGoalSign(Uniform team) const { return team == negativeXDefender_ ? -1.0 : 1.0; }
  // Where the team stands in the packet's teams[] now (0: listed first).
  std::size_t indexOf(Uniform team) const { return order_[0] == team ? 0 : 1; }
  // Which goal the team listed first defends: always the same one, since the order swaps with the ends.
  static constexpr double kFirstListedOwnGoalSign = -1.0;
  // The game's whistles so far (world time, s), and each team's messages counted and budget left.
  const std::vector<double>& whistles() const { return whistles_; }
  // A team message sent by a robot of `team`: counted in ready, set and playing.
  void countTeamMessage(Uniform team);
  std::uint64_t teamMessages(Uniform team) const { return messages_[team == Uniform::Red ? 0 : 1]; }
  int messageBudget(Uniform team) const { return data_.teams[indexOf(team)].messageBudget; }
  bool overBudget(Uniform team) const { return overBudget_[team == Uniform::Red ? 0 : 1]; }
  double matchTime() const { return matchTime_; }
  double secsRemaining() const { return halfRemaining_; }
  const std::vector<GoalRecord>& goals() const { return goals_; }
  const std::vector<PenaltyRecord>& penalties() const { return penalties_; }
  int ballOuts() const { return ballOuts_; }
  std::uint64_t returnsAccepted() const { return returnsAccepted_; }
  std::uint64_t returnsDropped() const { return returnsDropped_; }
  std::uint8_t teamNumber(Uniform team) const { return team == Uniform::Red ? options_.redTeam : options_.blueTeam; }
  // Kick-off positions: where robot `player` of a team defending `ownGoalSign` stands for a
  // kick-off (field frame), from the plan's team-frame slot turned to the team's side.
  static void kickoffPose(const KickoffPlan& plan, double ownGoalSign, int player, bool kicking, double& x, double& y,
                          double& theta);
  // The same from the default plan (defaultKickoffPath(), read once and checked against `field`
  // at the first call).
  static void kickoffPose(const FieldModel& field, double ownGoalSign, int player, bool kicking, double& x, double& y,
                          double& theta);
  // Sides at the start of a game: blue defends -x, red +x.
  static double firstHalfOwnGoalSign(Uniform team) { return team == Uniform::Blue ? -1.0 : 1.0; }
  const KickoffPlan& kickoffPlan() const { return plan_; }

 private:
  void setState(protocol::gc::State state);
  void placeForKickoff();
  void stepSet(double dt);
  void playOn(double dt);
  void endHalf();
  void changeEnds();
  void checkBall();
  void checkPenalties(double dt);
  void checkMotionInSet();
  void penalise(int robot, protocol::gc::Penalty penalty, double seconds);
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
  std::array<Uniform, 2> order_{Uniform::Blue, Uniform::Red};  // the packet's teams[] order
  Uniform negativeXDefender_ = Uniform::Blue;
  bool whistled_ = false;  // in Set: the whistle blew, the ball is in play
  std::array<std::array<double, 2>, kMaxSceneRobots> setPosition_{};
  std::vector<double> whistles_;
  std::array<std::uint64_t, 2> messages_{};
  std::array<bool, 2> overBudget_{};
  std::array<double, kMaxSceneRobots> inGoalBox_{};
  std::array<double, kMaxSceneRobots> penaltyLeft_{};
  std::vector<GoalRecord> goals_;
  std::vector<PenaltyRecord> penalties_;
  int ballOuts_ = 0;
  std::uint64_t returnsAccepted_ = 0;
  std::uint64_t returnsDropped_ = 0;
};

}  // namespace trot::sim
