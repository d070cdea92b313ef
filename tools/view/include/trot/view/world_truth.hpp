#pragma once
// The simulator's ball and robots as the view's truth, for the stepping thread of a match and of
// a single firmware over the simulator. Header only: the view's library does not need the
// simulator, its two users have it.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "trot/sim/world.hpp"
#include "trot/view/truth.hpp"

namespace trot::view {

// Ball, robot count and each robot's pose, fall and removal; penalties 0. `external[i]`: robot i
// is a firmware process over the bridge (none when the vector is shorter).
inline void copyWorldTruth(const sim::World& world, const std::vector<bool>& external, FieldTruth& truth) {
  truth.ballX = world.ballX();
  truth.ballY = world.ballY();
  truth.robotCount = std::min<int>(world.robotCount(), static_cast<int>(kMaxViewRobots));
  for (int i = 0; i < truth.robotCount; ++i) {
    const sim::SimRobot& r = world.robot(i);
    const auto index = static_cast<std::size_t>(i);
    truth.robots[index] = {r.team == sim::Uniform::Red,
                           static_cast<std::uint8_t>(r.player),
                           r.x,
                           r.y,
                           r.theta,
                           r.fallen,
                           r.removed,
                           index < external.size() && external[index],
                           0,
                           0};
  }
}

}  // namespace trot::view
