#pragma once
// Dead-ball time: spells of play in which the ball stays within stillMm of where it came to rest
// for minS or more (nobody goes for it). A spell ends when the ball moves away, play stops, or
// the referee puts the ball back (ball out, goal).
#include <vector>

#include "trot/evaluation/frame.hpp"

namespace trot::evaluation {

struct DeadBallSpell {
  double startMatchTime = 0.0;
  double durationS = 0.0;
  double x = 0.0, y = 0.0;                            // where the ball lay, field frame
  std::array<double, kTeams> ownGoalSign{1.0, -1.0};  // the sides at the time, for "whose half"
};

class DeadBall {
 public:
  explicit DeadBall(double minS = 5.0, double stillMm = 50.0) : minS_(minS), stillMm_(stillMm) { spells_.reserve(64); }
  void add(const Frame& frame);
  void finish();
  const std::vector<DeadBallSpell>& spells() const { return spells_; }
  double totalS() const;
  // The dead-ball time with the ball in `team`'s own half.
  double inOwnHalfS(int team) const;

 private:
  void close();

  double minS_;
  double stillMm_;
  bool open_ = false;
  DeadBallSpell current_;
  std::vector<DeadBallSpell> spells_;
};

}  // namespace trot::evaluation
