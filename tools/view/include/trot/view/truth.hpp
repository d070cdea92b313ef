#pragma once
// What only the simulator knows, as the view shows it: the true ball and robots, the score, the
// clock, the game state and each robot's penalty. Plain values, so that the stepping thread can
// publish them once per cognition frame without allocating.
#include <array>
#include <cstdint>

namespace trot::view {

constexpr std::size_t kMaxViewRobots = 8;

struct RobotTruth {
  bool red = true;
  std::uint8_t player = 1;
  double x = 0.0, y = 0.0, theta = 0.0;  // mm, rad
  bool fallen = false;
  bool removed = false;
  bool external = false;     // a firmware process over the bridge: its beliefs are not in this process
  std::uint8_t penalty = 0;  // GameController penalty code
  std::uint8_t secsTillUnpenalised = 0;
};

struct FieldTruth {
  bool valid = false;
  // False in a world without a referee (a single firmware over the simulator): no clock, score
  // or game state, only the ball and the robots.
  bool refereed = true;
  double time = 0.0;       // s of simulated time
  double matchTime = 0.0;  // s of play
  double secsRemaining = 0.0;
  std::uint8_t state = 0;  // GameController state
  bool firstHalf = true;
  bool inPlay = false;
  int redScore = 0;
  int blueScore = 0;
  double ballX = 0.0, ballY = 0.0;
  int robotCount = 0;
  std::array<RobotTruth, kMaxViewRobots> robots{};
};

}  // namespace trot::view
