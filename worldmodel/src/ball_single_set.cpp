#include "ball_monte_carlo.hpp"

namespace trot::worldmodel::detail {

SingleSetTracker::SingleSetTracker(const BallTrackerParams& params, bool scoreVelocity, std::uint64_t seed)
    : MonteCarloTracker(params, seed,
                        VelocityObserver(params.velocityWindow, params.velocityMaxGap, params.velocityMinObservations)),
      scoreVelocity_(scoreVelocity),
      samples_(static_cast<std::size_t>(std::max(1, params.samples))) {
  reset();
}

void SingleSetTracker::reset() {
  restart();
  for (auto& sample : samples_) randomize(sample, nullptr, nullptr);
}

void SingleSetTracker::randomize(Sample& sample, const Vec2* observation, const Vec2* observedVelocity) {
  sample.p = randomPosition(observation);
  sample.v = randomVelocity(observedVelocity);
  sample.s = 0.0F;
}

const BallEstimate& SingleSetTracker::update(const Vec2* observation, std::int64_t frame) {
  const Sighting seen = sight(observation, frame);
  observation = seen.position;
  const Vec2* observedVelocity = seen.velocity();
  const auto dt = static_cast<float>(seen.frames);

  // Steps 1-5: move every sample by its own velocity.
  for (auto& sample : samples_) {
    sample.p.x += sample.v.x * dt;
    sample.p.y += sample.v.y * dt;
    if (!params_.region.contains(sample.p)) randomize(sample, observation, observedVelocity);
  }
  // Steps 6-10 (and Fig. 3.5).
  if (observation != nullptr) {
    for (auto& sample : samples_) {
      const float d = length({sample.p.x - observation->x, sample.p.y - observation->y});
      sample.s = stepScore(sample.s, d, params_.tau, params_.maxUp, params_.maxDown);
    }
    if (scoreVelocity_ && observedVelocity != nullptr) {
      for (auto& sample : samples_) {
        const float d = length({sample.v.x - observedVelocity->x, sample.v.y - observedVelocity->y});
        sample.s = stepScore(sample.s, d, params_.tauV, params_.maxUpV, params_.maxDownV);
      }
    }
  }
  // Steps 11-22.
  float px = 0, py = 0, vx = 0, vy = 0, w = 0;
  resampleByScore(
      samples_, params_.threshold, [&](Sample& sample) { randomize(sample, observation, observedVelocity); },
      [&](const Sample& sample) {
        px += sample.s * sample.p.x;
        py += sample.s * sample.p.y;
        vx += sample.s * sample.v.x;
        vy += sample.s * sample.v.y;
        w += sample.s;
      });
  if (w > 0.0F) {
    estimate_ = {{px / w, py / w}, {vx / w, vy / w}, true};
  } else if (estimate_.valid) {
    // The printed procedure divides by w = 0 here; holding the prediction keeps the output finite.
    estimate_.position.x += estimate_.velocity.x * dt;
    estimate_.position.y += estimate_.velocity.y * dt;
  }
  return estimate_;
}

void SingleSetTracker::transform(const Pose2& motion) {
  for (auto& sample : samples_) {
    sample.p = toNewFrame(sample.p, motion);
    sample.v = rotateToNewFrame(sample.v, motion);
  }
  transformEstimate(motion);
}

}  // namespace trot::worldmodel::detail
