#include "trot/evaluation/dead_ball.hpp"

#include <cmath>

namespace trot::evaluation {

void DeadBall::add(const Frame& f) {
  if (!f.playing || f.ballReset()) {
    close();
    return;
  }
  if (open_ && std::hypot(f.ballX - current_.x, f.ballY - current_.y) <= stillMm_) {
    current_.durationS += f.dt;
    return;
  }
  close();
  open_ = true;
  current_ = DeadBallSpell{f.matchTime - f.dt, f.dt, f.ballX, f.ballY, f.ownGoalSign};
}

void DeadBall::close() {
  if (open_ && current_.durationS >= minS_ - 1e-9) spells_.push_back(current_);
  open_ = false;
}

void DeadBall::finish() { close(); }

double DeadBall::totalS() const {
  double total = 0.0;
  for (const auto& s : spells_) total += s.durationS;
  return total;
}

double DeadBall::inOwnHalfS(int team) const {
  double total = 0.0;
  for (const auto& s : spells_)
    if (-s.ownGoalSign[static_cast<std::size_t>(team)] * s.x < 0.0) total += s.durationS;
  return total;
}

}  // namespace trot::evaluation
