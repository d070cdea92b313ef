#include "ball_monte_carlo.hpp"

namespace trot::worldmodel::detail {

SingleSetTracker::SingleSetTracker(const BallTrackerParams& params, bool scoreVelocity, std::uint64_t seed)
    : params_(params),
      scoreVelocity_(scoreVelocity),
      rng_(seed),
      seed_(seed),
      samples_(static_cast<std::size_t>(std::max(1, params.samples))),
      velocityObserver_(params.velocityWindow, params.velocityMaxGap, params.velocityMinObservations) {
  reset();
}

void SingleSetTracker::reset() {
  rng_.reseed(seed_);
  for (auto& sample : samples_) randomize(sample, nullptr, nullptr);
  velocityObserver_.reset();
  estimate_ = {};
  started_ = false;
}

void SingleSetTracker::randomize(Sample& sample, const Vec2* observation, const Vec2* observedVelocity) {
  if (params_.injectNearObservation && observation != nullptr) {
    sample.p = {observation->x + params_.injectSigma * quickNormal(rng_),
                observation->y + params_.injectSigma * quickNormal(rng_)};
  } else {
    sample.p = {rng_.uniformf(params_.region.minX, params_.region.maxX),
                rng_.uniformf(params_.region.minY, params_.region.maxY)};
  }
  if (params_.injectNearObservation && observedVelocity != nullptr) {
    sample.v = {observedVelocity->x + params_.injectSigmaV * quickNormal(rng_),
                observedVelocity->y + params_.injectSigmaV * quickNormal(rng_)};
  } else {
    sample.v = {rng_.uniformf(-params_.maxSpeed, params_.maxSpeed), rng_.uniformf(-params_.maxSpeed, params_.maxSpeed)};
  }
  sample.s = 0.0F;
}

const BallEstimate& SingleSetTracker::update(const Vec2* observation, std::int64_t frame) {
  const int dt = framesSince(lastFrame_, started_, frame, params_.velocityMaxGap);
  if (observation != nullptr && !finite(*observation)) observation = nullptr;
  Vec2 vo;
  const bool haveVelocity = observation != nullptr && velocityObserver_.add(frame, *observation, vo);
  const Vec2* observedVelocity = haveVelocity ? &vo : nullptr;

  // Steps 1-5: move every sample by its own velocity.
  for (auto& sample : samples_) {
    sample.p.x += sample.v.x * static_cast<float>(dt);
    sample.p.y += sample.v.y * static_cast<float>(dt);
    if (!params_.region.contains(sample.p)) randomize(sample, observation, observedVelocity);
  }
  // Steps 6-10 (and Fig. 3.5).
  if (observation != nullptr) {
    for (auto& sample : samples_) {
      const float d = length({sample.p.x - observation->x, sample.p.y - observation->y});
      sample.s = stepScore(sample.s, d, params_.tau, params_.maxUp, params_.maxDown);
    }
    if (scoreVelocity_ && haveVelocity) {
      for (auto& sample : samples_) {
        const float d = length({sample.v.x - vo.x, sample.v.y - vo.y});
        sample.s = stepScore(sample.s, d, params_.tauV, params_.maxUpV, params_.maxDownV);
      }
    }
  }
  // Steps 11-22.
  float total = 0.0F;
  for (const auto& sample : samples_) total += sample.s;
  const float avgScore = total / static_cast<float>(samples_.size());
  float px = 0, py = 0, vx = 0, vy = 0, w = 0;
  for (auto& sample : samples_) {
    if (sample.s < avgScore * static_cast<float>(rng_.uniform())) {
      randomize(sample, observation, observedVelocity);
    } else if (sample.s > params_.threshold) {
      px += sample.s * sample.p.x;
      py += sample.s * sample.p.y;
      vx += sample.s * sample.v.x;
      vy += sample.s * sample.v.y;
      w += sample.s;
    }
  }
  if (w > 0.0F) {
    estimate_ = {{px / w, py / w}, {vx / w, vy / w}, true};
  } else if (estimate_.valid) {
    // The printed procedure divides by w = 0 here; holding the prediction keeps the output finite.
    estimate_.position.x += estimate_.velocity.x * static_cast<float>(dt);
    estimate_.position.y += estimate_.velocity.y * static_cast<float>(dt);
  }
  return estimate_;
}

void SingleSetTracker::transform(const Pose2& motion) {
  for (auto& sample : samples_) {
    sample.p = toNewFrame(sample.p, motion);
    sample.v = rotateToNewFrame(sample.v, motion);
  }
  velocityObserver_.transform(motion);
  estimate_.position = toNewFrame(estimate_.position, motion);
  estimate_.velocity = rotateToNewFrame(estimate_.velocity, motion);
}

}  // namespace trot::worldmodel::detail
