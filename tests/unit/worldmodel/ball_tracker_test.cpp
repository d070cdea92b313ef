#include "trot/worldmodel/ball_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "trot/experiments/ball_experiment.hpp"
#include "trot/util/rng.hpp"

namespace trot::worldmodel {
namespace {

TEST(BallMethodNames, RoundTrip) {
  for (const auto m : {BallMethod::TwoSets, BallMethod::TwoSetsLiteral, BallMethod::PositionOnly,
                       BallMethod::PositionVelocity, BallMethod::Kalman}) {
    const auto parsed = parseBallMethod(ballMethodName(m));
    ASSERT_TRUE(parsed.has_value());
    EXPECT_EQ(*parsed, m);
  }
  EXPECT_FALSE(parseBallMethod("two_sets").has_value());
}

// With no process noise and a very wide prior, the Kalman filter on a constant-velocity track
// must give the least-squares line through the measurements (closed form).
TEST(KalmanBallTracker, MatchesLeastSquaresLineWithoutProcessNoise) {
  BallTrackerParams p;
  p.kalmanAccelSigma = 0.0F;
  p.kalmanRadialSigma = 30.0F;
  p.kalmanTangentialSigma = 30.0F;  // isotropic, so each axis is an ordinary regression
  p.kalmanInitialSpeedSigma = 1.0e5F;
  auto tracker = makeBallTracker(BallMethod::Kalman, p, 1);
  const double xs[] = {100, 131, 149, 182, 197, 232, 248, 281};
  const double ys[] = {1000, 990, 985, 968, 962, 950, 937, 931};
  const int n = 8;
  for (int i = 0; i < n; ++i) {
    const Vec2 obs{static_cast<float>(xs[i]), static_cast<float>(ys[i])};
    tracker->update(&obs, i);
  }
  auto fit = [&](const double* v, double& slope, double& atEnd) {
    double st = 0, sv = 0, stt = 0, stv = 0;
    for (int i = 0; i < n; ++i) {
      st += i;
      sv += v[i];
      stt += i * i;
      stv += i * v[i];
    }
    slope = (n * stv - st * sv) / (n * stt - st * st);
    atEnd = (sv - slope * st) / n + slope * (n - 1);
  };
  double vx = 0, x = 0, vy = 0, y = 0;
  fit(xs, vx, x);
  fit(ys, vy, y);
  const BallEstimate& e = tracker->estimate();
  ASSERT_TRUE(e.valid);
  // The first measurement initialises the state with prior sigma 30 on position, which equals
  // one measurement's weight, so the closed form holds exactly up to the velocity prior.
  EXPECT_NEAR(e.position.x, x, 0.05);
  EXPECT_NEAR(e.position.y, y, 0.05);
  EXPECT_NEAR(e.velocity.x, vx, 0.01);
  EXPECT_NEAR(e.velocity.y, vy, 0.01);
}

TEST(BallTrackers, PredictThroughUnseenFramesAndStayFinite) {
  for (const auto m : {BallMethod::TwoSets, BallMethod::TwoSetsLiteral, BallMethod::PositionOnly,
                       BallMethod::PositionVelocity, BallMethod::Kalman}) {
    BallTrackerParams p;
    p.samples = 200;
    auto tracker = makeBallTracker(m, p, 7);
    for (int f = 0; f < 100; ++f) {
      const Vec2 obs{500.0F + 20.0F * static_cast<float>(f % 30), 300.0F};
      const BallEstimate& e = tracker->update(f < 30 ? &obs : nullptr, f);
      EXPECT_TRUE(std::isfinite(e.position.x) && std::isfinite(e.position.y)) << ballMethodName(m);
      EXPECT_TRUE(std::isfinite(e.velocity.x) && std::isfinite(e.velocity.y)) << ballMethodName(m);
    }
  }
}

TEST(BallTrackers, IgnoreNonFiniteObservations) {
  for (const auto m : {BallMethod::TwoSets, BallMethod::PositionOnly, BallMethod::Kalman}) {
    auto tracker = makeBallTracker(m, {}, 3);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const Vec2 bad[] = {{nan, 0.0F}, {inf, 5.0F}, {0.0F, -inf}, {1e30F, 1e30F}};
    int f = 0;
    for (int i = 0; i < 40; ++i) {
      const Vec2 good{1000.0F, 200.0F};
      tracker->update(i % 2 == 0 ? &good : &bad[i % 4], f++);
      const auto& e = tracker->estimate();
      EXPECT_TRUE(std::isfinite(e.position.x) && std::isfinite(e.position.y)) << ballMethodName(m);
      EXPECT_TRUE(std::isfinite(e.velocity.x) && std::isfinite(e.velocity.y)) << ballMethodName(m);
    }
  }
}

TEST(BallTrackers, TransformMovesEstimateIntoTheNewFrame) {
  auto tracker = makeBallTracker(BallMethod::Kalman, {}, 1);
  const Vec2 obs{1000.0F, 0.0F};
  tracker->update(&obs, 0);
  // The robot walks 200 mm forward and turns left by 90 degrees: the ball is now 800 mm to its right.
  tracker->transform({200.0F, 0.0F, std::numbers::pi_v<float> / 2.0F});
  EXPECT_NEAR(tracker->estimate().position.x, 0.0F, 1e-3F);
  EXPECT_NEAR(tracker->estimate().position.y, -800.0F, 1e-3F);
}

// What holds over many trials at 150 samples: the improved two-set method beats the literal
// Fig. 3.6 procedure while the ball is seen and far more while it is not
// (docs/results/ball-tracking.md).
TEST(BallExperiment, ImprovedTwoSetsBeatLiteralTwoSetsAt150Samples) {
  BallExperimentSpec spec;
  spec.sampleCounts = {150};
  spec.methods = {BallMethod::TwoSetsLiteral, BallMethod::TwoSets};
  spec.trials = 20;
  spec.seed = 1;
  const auto rows = runBallExperiment(spec);
  ASSERT_EQ(rows.size(), 4U);
  for (const bool obstacle : {false, true}) {
    const BallExperimentRow* literal = nullptr;
    const BallExperimentRow* improved = nullptr;
    for (const auto& r : rows)
      if (r.obstacle == obstacle) (r.method == BallMethod::TwoSets ? improved : literal) = &r;
    ASSERT_TRUE(literal != nullptr && improved != nullptr);
    EXPECT_LT(improved->tracking, literal->tracking) << (obstacle ? "obstacle" : "clear");
    EXPECT_LT(improved->prediction, 0.5 * literal->prediction) << (obstacle ? "obstacle" : "clear");
  }
}

TEST(BallExperiment, TwoSetsPredictFarBetterThanHoldingTheLastObservation) {
  BallExperimentSpec spec;
  spec.sampleCounts = {150};
  spec.methods = {BallMethod::TwoSets};
  spec.trials = 20;
  spec.seed = 5;
  for (const auto& r : runBallExperiment(spec))
    EXPECT_LT(r.prediction, 0.5 * r.holdLast) << (r.obstacle ? "obstacle" : "clear");
}

// The paper's ordering (section 3.3.4): at 150 samples the two-set method beats the
// position-only one, and its tracking error is below the raw observations' while the ball is
// seen. Three seeds of 20 trials: each below the raw error, and all 60 together by 5 % below
// position-only (measured: 45.8 against 50.7 mm; per seed 49.2/50.5, 45.0/55.2, 43.1/46.5).
TEST(BallExperiment, TwoSetsBeatPositionOnlyAt150Samples) {
  double twoSum = 0.0, posSum = 0.0;
  for (const std::uint64_t seed : {1U, 2U, 3U}) {
    BallExperimentSpec spec;
    spec.sampleCounts = {150};
    spec.methods = {BallMethod::PositionOnly, BallMethod::TwoSets};
    spec.trials = 20;
    spec.seed = seed;
    const BallExperimentRow* pos = nullptr;
    const BallExperimentRow* two = nullptr;
    const auto rows = runBallExperiment(spec);
    for (const auto& r : rows)
      if (!r.obstacle) (r.method == BallMethod::TwoSets ? two : pos) = &r;
    ASSERT_TRUE(pos != nullptr && two != nullptr);
    std::printf("seed %d: two-sets %.1f mm, pos %.1f mm, raw %.1f mm\n", static_cast<int>(seed), two->tracking,
                pos->tracking, two->raw);
    EXPECT_LT(two->tracking, 0.95 * two->raw) << "seed " << seed;
    twoSum += two->tracking / 3.0;
    posSum += pos->tracking / 3.0;
  }
  EXPECT_LT(twoSum, 0.95 * posSum);
}

// Fig. 3.8 (right): kicked at (400, 900), rebounds at (-220, 1400) and (-50, 500). Three to six
// frames after each rebound the two-set method is about as close as the Kalman filter.
TEST(BallExperiment, TwoSetsFollowReboundsAboutAsWellAsKalman) {
  BallScenarioSpec scenario;
  double two = 0.0, kalman = 0.0;
  const int trials = 20;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<int> rebounds;
    const BallScenario s =
        makeReboundScenario(scenario, Rng::stream(9, static_cast<std::uint64_t>(trial)).next(), &rebounds);
    ASSERT_EQ(rebounds.size(), 2U);
    for (const BallMethod m : {BallMethod::TwoSets, BallMethod::Kalman}) {
      BallTrackerParams p;
      p.samples = 300;
      auto tracker = makeBallTracker(m, p, Rng::stream(9, 100 + static_cast<std::uint64_t>(trial)).next());
      const BallRunErrors e = runBallScenario(*tracker, s);
      double sum = 0.0;
      for (const int f : rebounds)
        for (int k = 3; k <= 6; ++k) sum += e.perFrame[static_cast<std::size_t>(f + k)];
      (m == BallMethod::TwoSets ? two : kalman) += sum / 8.0 / trials;
    }
  }
  std::printf("error 3-6 frames after a rebound: two-sets %.1f mm, kalman %.1f mm\n", two, kalman);
  EXPECT_LT(two, 1.2 * kalman);
}

}  // namespace
}  // namespace trot::worldmodel
