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

}  // namespace trot::worldmodel::detail
