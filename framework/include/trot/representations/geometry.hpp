#pragma once
#include "trot/framework/fields.hpp"

namespace trot {
// Millimetres and radians throughout. Robot frame: x forward, y left, z up. Field frame: origin
// at the centre spot, x towards the yellow goal, y to the left; fixed by the landmarks, the same
// for both teams. Team frame (game.hpp, TeamFrame): x towards the goal the team attacks.
struct Vec2 {
  float x = 0.0F;
  float y = 0.0F;
  TROT_FIELDS(x, y)
};
struct Pose2 {
  float x = 0.0F;
  float y = 0.0F;
  float theta = 0.0F;
  TROT_FIELDS(x, y, theta)
};
}  // namespace trot
