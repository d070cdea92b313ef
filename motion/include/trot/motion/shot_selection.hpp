#pragma once
// Shot selection (Jolly Pochie ch. 7): six shootable areas in front of the robot (near and far,
// each left, centre, right) by five directions give the 30 shots. The behaviours pass the
// ball's place relative to the robot and the direction they want it to go; they get the area,
// the direction class and the motion to request. No allocation.
#include <optional>

#include "trot/motion/motion_file.hpp"
#include "trot/representations/geometry.hpp"

namespace trot::motion {

struct AreaBounds {
  float minX, maxX, minY, maxY;  // mm, ball centre in the robot frame
};
// Near x 140..200, far 200..270; left y 35..95, centre -35..35, right -95..-35 (the motion
// files' contact points sit at the areas' centres: data/motions/make_motions.py).
AreaBounds areaBounds(ShotArea area);
std::optional<ShotArea> shotArea(const Vec2& ballInRobot);
// The nearest of left (+90 deg), left oblique, forward, right oblique, right (-90 deg).
ShotDirection nearestDirection(float targetDirectionRad);

struct ShotChoice {
  bool inArea = false;           // false: the ball is in no area; approach it first
  ShotArea area = ShotArea::NC;
  ShotDirection direction = ShotDirection::Forward;
  const KeyframeMotion* motion = nullptr;  // request this by name
  float directionErrorRad = 0.0F;          // target minus the shot's nominal direction
};
ShotChoice selectShot(const MotionLibrary& library, const Vec2& ballInRobot, float targetDirectionRad);

}  // namespace trot::motion
