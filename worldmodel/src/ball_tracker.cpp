#include "trot/worldmodel/ball_tracker.hpp"

#include <array>
#include <utility>

#include "ball_kalman.hpp"
#include "ball_monte_carlo.hpp"

namespace trot::worldmodel {
namespace {
constexpr std::array<std::pair<BallMethod, std::string_view>, 5> kNames{{
    {BallMethod::TwoSets, "two-sets"},
    {BallMethod::TwoSetsLiteral, "two-sets-literal"},
    {BallMethod::PositionOnly, "pos"},
    {BallMethod::PositionVelocity, "pos-vel"},
    {BallMethod::Kalman, "kalman"},
}};
}  // namespace

std::optional<BallMethod> parseBallMethod(std::string_view name) {
  for (const auto& [method, text] : kNames)
    if (text == name) return method;
  return std::nullopt;
}

std::string_view ballMethodName(BallMethod method) {
  for (const auto& [m, text] : kNames)
    if (m == method) return text;
  return "unknown";
}

BallTrackerParams literalBallParams(BallTrackerParams base) {
  base.injectNearObservation = false;
  base.velocityWindow = 2;
  base.twoSetsVelocityWindow = 2;
  base.velocityMinObservations = 2;
  base.diffusion = 0.0F;
  base.diffusionV = 0.0F;
  base.drawVelocity = false;
  base.ageCorrection = false;
  base.gateDistance = 0.0F;
  base.velocityBreak = 0.0F;
  return base;
}

std::unique_ptr<BallTracker> makeBallTracker(BallMethod method, const BallTrackerParams& params, std::uint64_t seed) {
  switch (method) {
    case BallMethod::TwoSets:
      return std::make_unique<detail::TwoSetTracker>(params, seed);
    case BallMethod::TwoSetsLiteral:
      return std::make_unique<detail::TwoSetTracker>(literalBallParams(params), seed);
    case BallMethod::PositionOnly:
      return std::make_unique<detail::SingleSetTracker>(params, false, seed);
    case BallMethod::PositionVelocity:
      return std::make_unique<detail::SingleSetTracker>(params, true, seed);
    case BallMethod::Kalman:
      return std::make_unique<detail::KalmanBallTracker>(params);
  }
  return nullptr;
}

}  // namespace trot::worldmodel
