#pragma once
// Where the ball is during play, in each team's frame: the share of playing time in the field's
// thirds (own, middle, opponent's) and in the ten bins of NUbots' Figure 2 (from the own goal
// line to the opponent's, a tenth of the length each; a ball beyond a goal line counts in the end
// bin), and the time in each half for CMDragons' offense ratio (time in the opponent's half over
// time in the own half).
#include <array>
#include <optional>

#include "trot/evaluation/frame.hpp"

namespace trot::evaluation {

inline constexpr int kThirds = 3;
inline constexpr int kBins = 10;

struct BallZoneTimes {
  std::array<double, kThirds> thirdsS{};
  std::array<double, kBins> binsS{};
  double ownHalfS = 0.0;
  double opponentHalfS = 0.0;
  double playingS = 0.0;
  std::optional<double> offenseRatio() const;
  std::array<double, kThirds> thirdsShare() const;
  std::array<double, kBins> binsShare() const;
};

class BallZones {
 public:
  explicit BallZones(Geometry geometry) : geometry_(geometry) {}
  void add(const Frame& frame);
  const BallZoneTimes& times(int team) const { return times_[static_cast<std::size_t>(team)]; }

 private:
  Geometry geometry_;
  std::array<BallZoneTimes, kTeams> times_{};
};

}  // namespace trot::evaluation
