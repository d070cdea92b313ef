#pragma once
// The simulation behind Fig. 3.3-3.7 of Jolly Pochie's report: a robot standing still watches a
// ball roll from (800, 1300) to (-800, 1300) in 20 frames, observed with strong noise in y
// (distance) and weak noise in x, then unseen for 20 more frames; optionally an obstacle hides
// the middle of the path.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "trot/worldmodel/ball_tracker.hpp"

namespace trot::worldmodel {

struct BallScenario {
  std::vector<Vec2> truth;
  std::vector<std::optional<Vec2>> observations;
  int seenFrames = 20;  // frames [0, seenFrames) are the visible stretch, the rest are predicted
};

struct BallScenarioSpec {
  float noiseX = 15.0F;  // mm, sigma
  float noiseY = 64.0F;
  bool obstacle = false;
  float obstacleHalfWidth = 250.0F;  // |x| below this is hidden behind the obstacle
  int seenFrames = 20;
  int unseenFrames = 20;
};
BallScenario makeRollingBallScenario(const BallScenarioSpec& spec, std::uint64_t seed);
// A ball kicked at (400, 900), rebounding at (-220, 1400) and (-50, 500) as in Fig. 3.8 (right),
// always seen; `reboundFrames` are the frames of the two rebounds.
BallScenario makeReboundScenario(const BallScenarioSpec& spec, std::uint64_t seed, std::vector<int>* reboundFrames);

struct BallRunErrors {
  double tracking = 0.0;    // mean error over the visible stretch
  double prediction = 0.0;  // mean error over the unseen frames after it
  double raw = 0.0;         // mean error of the observations themselves
  double holdLast = 0.0;    // prediction error of holding the last observation
  std::vector<double> perFrame;
};
// Runs one tracker over a scenario. A frame without a valid estimate scores the observation
// (what the firmware reports then), or the previous answer when there is none.
BallRunErrors runBallScenario(BallTracker& tracker, const BallScenario& scenario);

struct BallExperimentSpec {
  std::vector<int> sampleCounts{10, 20, 50, 100, 150, 200, 300, 500, 700, 1000};
  std::vector<BallMethod> methods{BallMethod::PositionOnly, BallMethod::PositionVelocity, BallMethod::TwoSets,
                                  BallMethod::TwoSetsLiteral, BallMethod::Kalman};
  int trials = 5;
  std::uint64_t seed = 1;
  BallTrackerParams params;
  BallScenarioSpec scenario;
};

struct BallExperimentRow {
  bool obstacle = false;
  BallMethod method = BallMethod::TwoSets;
  int samples = 0;
  double tracking = 0.0;
  double prediction = 0.0;
  double raw = 0.0;
  double holdLast = 0.0;
};
// Both situations (without and with the obstacle), every method and sample count, averaged
// over the trials; trial k sees the same observations for every method.
std::vector<BallExperimentRow> runBallExperiment(const BallExperimentSpec& spec);
std::string ballExperimentCsv(const std::vector<BallExperimentRow>& rows);

}  // namespace trot::worldmodel
