#pragma once
// Who has the ball during play: the share of playing time in which a team has the robot nearest
// to the ball (a tie counts for neither), in which it touched the ball last, and both at once
// (its possession); and the share in which at most two of its robots are within crowdMm of the
// ball (the crowding figure: a team that swarms the ball scores low).
#include <array>

#include "trot/evaluation/frame.hpp"

namespace trot::evaluation {

struct PossessionTimes {
  double nearestS = 0.0;
  double lastTouchS = 0.0;
  double possessionS = 0.0;
  double uncrowdedS = 0.0;
};

class Possession {
 public:
  explicit Possession(double crowdMm = 500.0) : crowdMm_(crowdMm) {}
  void add(const Frame& frame);
  const PossessionTimes& times(int team) const { return times_[static_cast<std::size_t>(team)]; }
  double playingS() const { return playingS_; }

 private:
  double crowdMm_;
  double playingS_ = 0.0;
  std::array<PossessionTimes, kTeams> times_{};
};

}  // namespace trot::evaluation
