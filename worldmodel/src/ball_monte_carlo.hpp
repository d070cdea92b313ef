#pragma once
// The Monte-Carlo ball trackers of section 3.3 (internal; use makeBallTracker).
#include <vector>

#include "ball_common.hpp"
#include "trot/util/rng.hpp"

namespace trot::worldmodel::detail {

// What both trackers share: the seeded draws of new samples, the observed velocity v_o, the
// estimate, and the report's step that resamples by score and averages the good samples.
class MonteCarloTracker : public BallTracker {
 public:
  const BallEstimate& estimate() const final { return estimate_; }

 protected:
  MonteCarloTracker(const BallTrackerParams& params, std::uint64_t seed, const VelocityObserver& velocityObserver);

  // One frame's input: the observation (null when none, or not finite) and v_o when known.
  struct Sighting {
    int frames = 1;  // since the last update
    const Vec2* position = nullptr;
    bool hasVelocity = false;
    Vec2 observedVelocity;
    const Vec2* velocity() const { return hasVelocity ? &observedVelocity : nullptr; }
  };
  Sighting sight(const Vec2* observation, std::int64_t frame);
  // The draws start again from the seed; nothing is seen or estimated yet.
  void restart();
  // Applies the frame's motion to the observed velocity's history and to the estimate.
  void transformEstimate(const Pose2& motion);

  // A new sample: near the observation when told to inject there, else anywhere allowed. Here, so
  // that the trackers' per-sample loops inline them.
  Vec2 randomPosition(const Vec2* observation) {
    if (params_.injectNearObservation && observation != nullptr)
      return {observation->x + params_.injectSigma * quickNormal(rng_),
              observation->y + params_.injectSigma * quickNormal(rng_)};
    return {rng_.uniformf(params_.region.minX, params_.region.maxX),
            rng_.uniformf(params_.region.minY, params_.region.maxY)};
  }
  Vec2 randomVelocity(const Vec2* observedVelocity) {
    if (params_.injectNearObservation && observedVelocity != nullptr)
      return {observedVelocity->x + params_.injectSigmaV * quickNormal(rng_),
              observedVelocity->y + params_.injectSigmaV * quickNormal(rng_)};
    return {rng_.uniformf(-params_.maxSpeed, params_.maxSpeed), rng_.uniformf(-params_.maxSpeed, params_.maxSpeed)};
  }

  // Steps 11-22 of Fig. 3.2: a sample scoring below the mean score times a uniform draw is drawn
  // anew (`redraw`); of the others, those scoring above `threshold` are handed to `add`, which
  // sums them for the score-weighted mean.
  template <class Samples, class Redraw, class Add>
  void resampleByScore(Samples& samples, float threshold, Redraw redraw, Add add) {
    float total = 0.0F;
    for (const auto& sample : samples) total += sample.s;
    const float avgScore = total / static_cast<float>(samples.size());
    for (auto& sample : samples) {
      if (sample.s < avgScore * static_cast<float>(rng_.uniform())) {
        redraw(sample);
      } else if (sample.s > threshold) {
        add(sample);
      }
    }
  }

  BallTrackerParams params_;
  Rng rng_;
  VelocityObserver velocityObserver_;
  BallEstimate estimate_;

 private:
  std::uint64_t seed_;
  std::int64_t lastFrame_ = 0;
  bool started_ = false;
};

// Fig. 3.2 (scored on position), optionally with Fig. 3.5 (also scored on velocity): one set
// of samples <p, v, s>.
class SingleSetTracker final : public MonteCarloTracker {
 public:
  SingleSetTracker(const BallTrackerParams& params, bool scoreVelocity, std::uint64_t seed);
  void reset() override;
  const BallEstimate& update(const Vec2* observation, std::int64_t frame) override;
  void transform(const Pose2& motion) override;

 private:
  struct Sample {
    Vec2 p;
    Vec2 v;
    float s = 0.0F;
  };
  void randomize(Sample& sample, const Vec2* observation, const Vec2* observedVelocity);
  bool scoreVelocity_;
  std::vector<Sample> samples_;
};

// Fig. 3.6: a set of positions <p, s> moved by the estimated velocity, and a separate set of
// velocities <v, s>.
class TwoSetTracker final : public MonteCarloTracker {
 public:
  TwoSetTracker(const BallTrackerParams& params, std::uint64_t seed);
  void reset() override;
  const BallEstimate& update(const Vec2* observation, std::int64_t frame) override;
  void transform(const Pose2& motion) override;

 private:
  struct Sample {
    Vec2 value;
    float s = 0.0F;
    float age = 0.0F;  // frames since drawn (positions only)
  };
  Vec2 velocityUpdate(const Vec2* observedVelocity);
  void drawVelocities();
  Vec2 drawnVelocity(std::size_t sample, Vec2 fallback);
  void movePositions(Vec2 velocity, Vec2 previous, int frames, const Vec2* observation);
  void scorePositions(const Vec2& observation);
  template <class Draw>
  bool resampledMean(std::vector<Sample>& set, float threshold, Draw draw, Vec2& mean);
  std::vector<Sample> positions_;
  std::vector<Sample> velocities_;
  std::vector<float> cumulative_;     // running sum of velocity scores, for drawing by score
  std::vector<std::uint32_t> drawn_;  // this frame's velocity index per position sample
  std::size_t drawOffset_ = 0;
  bool drawnValid_ = false;
  bool velocityValid_ = false;
};

}  // namespace trot::worldmodel::detail
