#include "ball_monte_carlo.hpp"

namespace trot::worldmodel::detail {

TwoSetTracker::TwoSetTracker(const BallTrackerParams& params, std::uint64_t seed)
    : MonteCarloTracker(params, seed,
                        VelocityObserver(params.twoSetsVelocityWindow, params.velocityMaxGap,
                                         params.velocityMinObservations, params.velocityBreak)),
      positions_(static_cast<std::size_t>(std::max(1, params.samples))),
      velocities_(static_cast<std::size_t>(std::max(1, params.samples))),
      cumulative_(velocities_.size()),
      drawn_(positions_.size()) {
  reset();
}

void TwoSetTracker::reset() {
  restart();
  for (auto& sample : positions_) sample = {randomPosition(nullptr), 0.0F, 0.0F};
  for (auto& sample : velocities_) sample = {randomVelocity(nullptr), 0.0F, 0.0F};
  velocityValid_ = false;
}

// Draws one velocity per position sample by score: stratified (one uniform offset, then n evenly
// spaced points through the cumulative scores, in one pass), handed out from a random starting
// sample so that which position gets which velocity changes every frame. Costs O(n), where a
// binary search per sample cost half of the update.
void TwoSetTracker::drawVelocities() {
  float running = 0.0F;
  for (std::size_t i = 0; i < velocities_.size(); ++i) {
    running += velocities_[i].s > params_.thresholdV ? velocities_[i].s : 0.0F;
    cumulative_[i] = running;
  }
  const std::size_t n = drawn_.size();
  const float total = cumulative_.back();
  drawnValid_ = total > 0.0F;
  if (!drawnValid_) return;
  const float step = total / static_cast<float>(n);
  float u = static_cast<float>(rng_.uniform()) * step;
  std::size_t k = 0;
  const std::size_t last = cumulative_.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    while (k < last && cumulative_[k] <= u) ++k;
    drawn_[i] = static_cast<std::uint32_t>(k);
    u += step;
  }
  drawOffset_ = static_cast<std::size_t>(rng_.below(n));
}

Vec2 TwoSetTracker::drawnVelocity(std::size_t sample, Vec2 fallback) {
  // Before any velocity scores above t_v, the set is still the prior: draw from all of it, so
  // the position samples spread over the possible motions instead of standing still.
  if (!drawnValid_) return velocityValid_ ? fallback : velocities_[rng_.below(velocities_.size())].value;
  std::size_t j = sample + drawOffset_;
  if (j >= drawn_.size()) j -= drawn_.size();
  return velocities_[drawn_[j]].value;
}

// The score-weighted mean of the set's samples above `threshold` after resampling (a sample drawn
// anew takes `draw()`); false when no sample is above it.
template <class Draw>
bool TwoSetTracker::resampledMean(std::vector<Sample>& set, float threshold, Draw draw, Vec2& mean) {
  float x = 0, y = 0, w = 0;
  resampleByScore(
      set, threshold,
      [&](Sample& sample) {
        sample = {draw(), 0.0F, 0.0F};
      },
      [&](const Sample& sample) {
        x += sample.s * sample.value.x;
        y += sample.s * sample.value.y;
        w += sample.s;
      });
  if (!(w > 0.0F)) return false;
  mean = {x / w, y / w};
  return true;
}

// VelocityUpdate of Fig. 3.6. The printed step 1 tests p_o; v_o is what is scored, so the
// scores move only when v_o exists (from the second sighting on).
Vec2 TwoSetTracker::velocityUpdate(const Vec2* observedVelocity) {
  if (params_.diffusionV > 0.0F) {
    for (auto& sample : velocities_) {
      sample.value.x += params_.diffusionV * quickNormal(rng_);
      sample.value.y += params_.diffusionV * quickNormal(rng_);
    }
  }
  if (observedVelocity != nullptr) {
    for (auto& sample : velocities_) {
      const float d = length({sample.value.x - observedVelocity->x, sample.value.y - observedVelocity->y});
      sample.s = stepScore(sample.s, d, params_.tauV, params_.maxUpV, params_.maxDownV);
    }
  }
  Vec2 mean;
  if (resampledMean(
          velocities_, params_.thresholdV, [&] { return randomVelocity(observedVelocity); }, mean)) {
    velocityValid_ = true;
    return mean;
  }
  // Nothing above t_v yet: the ball is taken as still rather than dividing by zero.
  return velocityValid_ ? estimate_.velocity : Vec2{};
}

// The printed motion step has no noise: all samples share v_e and move rigidly, so samples
// placed by an early, wrong v_e never fall away from the cloud. A little diffusion lets them.
// Age correction: v_e improves as observations come in; a sample drawn `age` frames ago is
// moved as if today's v_e had held since, i.e. by v_e plus the change of v_e times its age.
// `previous` is the velocity the samples moved by last frame (0 before any was known).
void TwoSetTracker::movePositions(Vec2 ve, Vec2 previous, int dt, const Vec2* observation) {
  const float spread = params_.diffusion * std::sqrt(static_cast<float>(dt));
  const Vec2 change = params_.ageCorrection ? Vec2{ve.x - previous.x, ve.y - previous.y} : Vec2{};
  const auto frames = static_cast<float>(dt);
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    Sample& sample = positions_[i];
    const Vec2 v = params_.drawVelocity ? drawnVelocity(i, ve) : ve;
    sample.value.x += v.x * frames + change.x * sample.age;
    sample.value.y += v.y * frames + change.y * sample.age;
    sample.age += frames;
    if (spread > 0.0F) {
      sample.value.x += spread * quickNormal(rng_);
      sample.value.y += spread * quickNormal(rng_);
    }
    if (!params_.region.contains(sample.value)) sample = {randomPosition(observation), 0.0F, 0.0F};
  }
}

void TwoSetTracker::scorePositions(const Vec2& observation) {
  // A sample far beyond the noise of the observation is as good as out of the field. But when
  // most of the set is that far, the observation itself may be the outlier: then only a
  // detected change of motion (the velocity fit broke) clears the set.
  float gate2 = params_.gateDistance * params_.gateDistance;
  if (gate2 > 0.0F && !velocityObserver_.broke()) {
    std::size_t far = 0;
    for (const auto& sample : positions_) {
      const float dx = sample.value.x - observation.x;
      const float dy = sample.value.y - observation.y;
      far += dx * dx + dy * dy > gate2 ? 1U : 0U;
    }
    if (2 * far > positions_.size()) gate2 = 0.0F;
  }
  for (auto& sample : positions_) {
    const float dx = sample.value.x - observation.x;
    const float dy = sample.value.y - observation.y;
    const float d2 = dx * dx + dy * dy;
    if (gate2 > 0.0F && d2 > gate2) {
      sample = {randomPosition(&observation), 0.0F, 0.0F};
      continue;
    }
    sample.s = stepScore(sample.s, std::sqrt(d2), params_.tau, params_.maxUp, params_.maxDown);
  }
}

const BallEstimate& TwoSetTracker::update(const Vec2* observation, std::int64_t frame) {
  const Sighting seen = sight(observation, frame);
  observation = seen.position;
  const Vec2* observedVelocity = seen.velocity();
  // A change of motion: the old velocities are history, draw the set anew around v_o.
  if (observedVelocity != nullptr && velocityObserver_.broke())
    for (auto& sample : velocities_) sample = {randomVelocity(observedVelocity), 0.0F, 0.0F};

  const Vec2 previous = estimate_.velocity;
  const Vec2 ve = velocityUpdate(observedVelocity);
  if (params_.drawVelocity) drawVelocities();
  movePositions(ve, previous, seen.frames, observation);
  if (observation != nullptr) scorePositions(*observation);
  Vec2 mean;
  if (resampledMean(
          positions_, params_.threshold, [&] { return randomPosition(observation); }, mean)) {
    estimate_.position = mean;
    estimate_.valid = true;
  } else if (estimate_.valid) {
    estimate_.position.x += ve.x * static_cast<float>(seen.frames);
    estimate_.position.y += ve.y * static_cast<float>(seen.frames);
  }
  estimate_.velocity = ve;
  return estimate_;
}

void TwoSetTracker::transform(const Pose2& motion) {
  for (auto& sample : positions_) sample.value = toNewFrame(sample.value, motion);
  for (auto& sample : velocities_) sample.value = rotateToNewFrame(sample.value, motion);
  transformEstimate(motion);
}

}  // namespace trot::worldmodel::detail
