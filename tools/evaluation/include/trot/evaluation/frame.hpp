#pragma once
// What the match metrics see of one simulation step: the ball, the robots, who touched the ball
// last, who kicked in this step, and what the referee did. The recorder (recorder.hpp) fills one
// from the World and the Referee after every step; a unit test writes them by hand. Teams are
// indices (0 red, 1 blue) and each metric is computed in a team's own frame: own goal at -x,
// from the side the team defends in that frame (it changes at half time when the ends change).
#include <array>
#include <cstdint>

#include "trot/framework/field_model.hpp"
#include "trot/sim/renderer.hpp"

namespace trot::evaluation {

inline constexpr int kTeams = 2;
inline constexpr int kMaxRobots = static_cast<int>(sim::kMaxSceneRobots);
constexpr int other(int team) { return 1 - team; }
inline const char* teamName(int team) { return team == 0 ? "red" : "blue"; }

struct RobotState {
  int team = 0;
  int player = 0;
  double x = 0.0, y = 0.0;
  bool active = true;  // on the field (not penalised, not withdrawn)
};

struct Frame {
  double t = 0.0;                   // simulated time at the end of the step (s)
  double dt = 0.0;                  // length of the step (s)
  double matchTime = 0.0;           // the referee's playing clock (s)
  bool playing = false;             // the game state is Playing: only such steps count as play
  double ballX = 0.0, ballY = 0.0;  // after the step (after any placement by the referee)
  int lastTouch = -1;               // robot index, -1: nobody yet
  std::uint32_t kicked = 0;         // bit i: robot i kicked the ball in this step
  bool ballOut = false;             // the ball went out in this step and was put back
  bool goal = false;                // a goal was scored in this step (the ball is back on the spot)
  // +1: the team defends the +x goal, -1: the -x goal.
  std::array<double, kTeams> ownGoalSign{1.0, -1.0};
  int robotCount = 0;
  std::array<RobotState, kMaxRobots> robots{};

  // The point (x, y) of the field frame in `team`'s frame (own goal at -x).
  double teamX(int team, double x) const { return -ownGoalSign[static_cast<std::size_t>(team)] * x; }
  double teamY(int team, double y) const { return -ownGoalSign[static_cast<std::size_t>(team)] * y; }
  const RobotState& robot(int i) const { return robots[static_cast<std::size_t>(i)]; }
  // The referee put the ball back in this step: its position is not where play took it.
  bool ballReset() const { return ballOut || goal; }
};

// The field's sizes the metrics need (mm).
struct Geometry {
  double halfLength = 2700.0;
  double halfWidth = 1800.0;
  double goalHalfWidth = 400.0;
  double ballRadius = 42.5;
  static Geometry of(const FieldModel& field);
};

}  // namespace trot::evaluation
