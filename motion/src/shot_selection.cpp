#include "trot/motion/shot_selection.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace trot::motion {

AreaBounds areaBounds(ShotArea area) {
  constexpr std::array<AreaBounds, kShotAreaCount> kBounds = {{
      {140, 200, 35, 95}, {140, 200, -35, 35}, {140, 200, -95, -35},
      {200, 270, 35, 95}, {200, 270, -35, 35}, {200, 270, -95, -35},
  }};
  return kBounds[static_cast<std::size_t>(area)];
}

std::optional<ShotArea> shotArea(const Vec2& ball) {
  for (std::size_t a = 0; a < kShotAreaCount; ++a) {
    const AreaBounds b = areaBounds(static_cast<ShotArea>(a));
    if (ball.x >= b.minX && ball.x < b.maxX && ball.y >= b.minY && ball.y <= b.maxY) return static_cast<ShotArea>(a);
  }
  return std::nullopt;
}

ShotDirection nearestDirection(float target) {
  const float wrapped = std::remainder(target, 2.0F * std::numbers::pi_v<float>);
  ShotDirection best = ShotDirection::Forward;
  float bestError = 1e9F;
  for (std::size_t d = 0; d < kShotDirectionCount; ++d) {
    const auto direction = static_cast<ShotDirection>(d);
    const float error = std::abs(wrapped - nominalDirectionRad(direction));
    if (error < bestError) {
      bestError = error;
      best = direction;
    }
  }
  return best;
}

ShotChoice selectShot(const MotionLibrary& library, const Vec2& ball, float target) {
  ShotChoice choice;
  choice.direction = nearestDirection(target);
  choice.directionErrorRad =
      std::remainder(target - nominalDirectionRad(choice.direction), 2.0F * std::numbers::pi_v<float>);
  const auto area = shotArea(ball);
  if (!area) return choice;
  choice.inArea = true;
  choice.area = *area;
  choice.motion = library.shot(choice.area, choice.direction);
  return choice;
}

}  // namespace trot::motion
