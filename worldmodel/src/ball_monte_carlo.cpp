#include "ball_monte_carlo.hpp"

namespace trot::worldmodel::detail {

MonteCarloTracker::MonteCarloTracker(const BallTrackerParams& params, std::uint64_t seed,
                                     const VelocityObserver& velocityObserver)
    : params_(params), rng_(seed), velocityObserver_(velocityObserver), seed_(seed) {}

MonteCarloTracker::Sighting MonteCarloTracker::sight(const Vec2* observation, std::int64_t frame) {
  Sighting seen;
  seen.frames = framesSince(lastFrame_, started_, frame, params_.velocityMaxGap);
  seen.position = observation != nullptr && finite(*observation) ? observation : nullptr;
  seen.hasVelocity = seen.position != nullptr && velocityObserver_.add(frame, *seen.position, seen.observedVelocity);
  return seen;
}

void MonteCarloTracker::restart() {
  rng_.reseed(seed_);
  velocityObserver_.reset();
  estimate_ = {};
  started_ = false;
}

void MonteCarloTracker::transformEstimate(const Pose2& motion) {
  velocityObserver_.transform(motion);
  estimate_.position = toNewFrame(estimate_.position, motion);
  estimate_.velocity = rotateToNewFrame(estimate_.velocity, motion);
}

Vec2 MonteCarloTracker::randomPosition(const Vec2* observation) {
  if (params_.injectNearObservation && observation != nullptr)
    return {observation->x + params_.injectSigma * quickNormal(rng_),
            observation->y + params_.injectSigma * quickNormal(rng_)};
  return {rng_.uniformf(params_.region.minX, params_.region.maxX),
          rng_.uniformf(params_.region.minY, params_.region.maxY)};
}

Vec2 MonteCarloTracker::randomVelocity(const Vec2* observedVelocity) {
  if (params_.injectNearObservation && observedVelocity != nullptr)
    return {observedVelocity->x + params_.injectSigmaV * quickNormal(rng_),
            observedVelocity->y + params_.injectSigmaV * quickNormal(rng_)};
  return {rng_.uniformf(-params_.maxSpeed, params_.maxSpeed), rng_.uniformf(-params_.maxSpeed, params_.maxSpeed)};
}

}  // namespace trot::worldmodel::detail
