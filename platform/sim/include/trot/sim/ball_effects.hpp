#pragma once
// What a motion does to the ball during its contact phase. The simulator's own small table,
// used until the motion library publishes its per-motion effect table: the motion name from
// JointTargets.motion, the steps (JointTargets.motionStep) of the contact phase, the point on
// the robot (body frame, mm) that meets the ball, the reach around that point, and the ball's
// new velocity (direction relative to the body heading, speed). A speed of 0 is a trap: the
// ball stops at the contact point.
#include <cstdint>
#include <string_view>

namespace trot::sim {

struct BallEffect {
  std::string_view motion;
  std::uint16_t firstStep = 0;
  std::uint16_t lastStep = 0;
  double directionDeg = 0.0;
  double speedMmS = 0.0;
  double reachMm = 0.0;
  double pointX = 0.0;
  double pointY = 0.0;
};

// The effect of `motion`, or nullptr when it has none.
const BallEffect* findBallEffect(std::string_view motion);

}  // namespace trot::sim
