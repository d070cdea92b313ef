#include "trot/evaluation/ball_zones.hpp"

#include <algorithm>
#include <cmath>

namespace trot::evaluation {
namespace {
int binOf(double teamX, double halfLength, int bins) {
  const double along = (teamX + halfLength) / (2.0 * halfLength);
  return std::clamp(static_cast<int>(std::floor(along * bins)), 0, bins - 1);
}

template <std::size_t N>
std::array<double, N> shares(const std::array<double, N>& seconds, double total) {
  std::array<double, N> out{};
  if (total <= 0.0) return out;
  for (std::size_t i = 0; i < N; ++i) out[i] = seconds[i] / total;
  return out;
}
}  // namespace

std::optional<double> BallZoneTimes::offenseRatio() const {
  if (ownHalfS <= 0.0) return std::nullopt;
  return opponentHalfS / ownHalfS;
}
std::array<double, kThirds> BallZoneTimes::thirdsShare() const { return shares(thirdsS, playingS); }
std::array<double, kBins> BallZoneTimes::binsShare() const { return shares(binsS, playingS); }

void BallZones::add(const Frame& f) {
  if (!f.playing || f.ballReset()) return;
  for (int team = 0; team < kTeams; ++team) {
    BallZoneTimes& t = times_[static_cast<std::size_t>(team)];
    const double x = f.teamX(team, f.ballX);
    t.playingS += f.dt;
    t.thirdsS[static_cast<std::size_t>(binOf(x, geometry_.halfLength, kThirds))] += f.dt;
    t.binsS[static_cast<std::size_t>(binOf(x, geometry_.halfLength, kBins))] += f.dt;
    // The ball exactly on the halfway line is in neither half.
    if (x > 0.0) t.opponentHalfS += f.dt;
    if (x < 0.0) t.ownHalfS += f.dt;
  }
}

}  // namespace trot::evaluation
