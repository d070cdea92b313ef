#pragma once
// The Monte-Carlo ball trackers of section 3.3 (internal; use makeBallTracker).
#include <vector>

#include "ball_common.hpp"
#include "trot/util/rng.hpp"

namespace trot::worldmodel::detail {

// Fig. 3.2 (scored on position), optionally with Fig. 3.5 (also scored on velocity): one set
// of samples <p, v, s>.
class SingleSetTracker final : public BallTracker {
 public:
  SingleSetTracker(const BallTrackerParams& params, bool scoreVelocity, std::uint64_t seed);
  void reset() override;
  const BallEstimate& update(const Vec2* observation, std::int64_t frame) override;
  void transform(const Pose2& motion) override;
  const BallEstimate& estimate() const override { return estimate_; }

 private:
  struct Sample {
    Vec2 p;
    Vec2 v;
    float s = 0.0F;
  };
  void randomize(Sample& sample, const Vec2* observation, const Vec2* observedVelocity);
  BallTrackerParams params_;
  bool scoreVelocity_;
  Rng rng_;
  std::uint64_t seed_;
  std::vector<Sample> samples_;
  VelocityObserver velocityObserver_;
  BallEstimate estimate_;
  std::int64_t lastFrame_ = 0;
  bool started_ = false;
};

// Fig. 3.6: a set of positions <p, s> moved by the estimated velocity, and a separate set of
// velocities <v, s>.
class TwoSetTracker final : public BallTracker {
 public:
  TwoSetTracker(const BallTrackerParams& params, std::uint64_t seed);
  void reset() override;
  const BallEstimate& update(const Vec2* observation, std::int64_t frame) override;
  void transform(const Pose2& motion) override;
  const BallEstimate& estimate() const override { return estimate_; }

 private:
  struct Sample {
    Vec2 value;
    float s = 0.0F;
    float age = 0.0F;  // frames since drawn (positions only)
  };
  Vec2 velocityUpdate(const Vec2* observedVelocity);
  Vec2 randomPosition(const Vec2* observation);
  Vec2 randomVelocity(const Vec2* observedVelocity);
  void drawVelocities();
  Vec2 drawnVelocity(std::size_t sample, Vec2 fallback);
  BallTrackerParams params_;
  Rng rng_;
  std::uint64_t seed_;
  std::vector<Sample> positions_;
  std::vector<Sample> velocities_;
  std::vector<float> cumulative_;     // running sum of velocity scores, for drawing by score
  std::vector<std::uint32_t> drawn_;  // this frame's velocity index per position sample
  std::size_t drawOffset_ = 0;
  bool drawnValid_ = false;
  VelocityObserver velocityObserver_;
  BallEstimate estimate_;
  bool velocityValid_ = false;
  std::int64_t lastFrame_ = 0;
  bool started_ = false;
};

}  // namespace trot::worldmodel::detail
