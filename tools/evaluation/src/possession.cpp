#include "trot/evaluation/possession.hpp"

#include <cmath>
#include <limits>

namespace trot::evaluation {

void Possession::add(const Frame& f) {
  if (!f.playing || f.ballReset()) return;
  playingS_ += f.dt;
  std::array<double, kTeams> nearest{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  std::array<int, kTeams> close{};
  for (int i = 0; i < f.robotCount; ++i) {
    const RobotState& r = f.robot(i);
    if (!r.active) continue;
    const double d = std::hypot(r.x - f.ballX, r.y - f.ballY);
    const auto team = static_cast<std::size_t>(r.team);
    if (d < nearest[team]) nearest[team] = d;
    if (d < crowdMm_) ++close[team];
  }
  const int toucher = f.lastTouch >= 0 ? f.robot(f.lastTouch).team : -1;
  for (int team = 0; team < kTeams; ++team) {
    PossessionTimes& t = times_[static_cast<std::size_t>(team)];
    const bool isNearest = nearest[static_cast<std::size_t>(team)] < nearest[static_cast<std::size_t>(other(team))];
    if (isNearest) t.nearestS += f.dt;
    if (toucher == team) t.lastTouchS += f.dt;
    if (isNearest && toucher == team) t.possessionS += f.dt;
    if (close[static_cast<std::size_t>(team)] <= 2) t.uncrowdedS += f.dt;
  }
}

}  // namespace trot::evaluation
