// Speed of the world model's per-frame work: one self-localisation update (200 particles, 10
// observations) and one ball-tracker update per method.
#include <benchmark/benchmark.h>

#include <cmath>
#include <utility>

#include "trot/worldmodel/ball_tracker.hpp"
#include "trot/worldmodel/observation_model.hpp"
#include "trot/worldmodel/self_localisation.hpp"

namespace {
using namespace trot;
using namespace trot::worldmodel;

const FieldModel& field() {
  static const FieldModel f = loadField(defaultFieldPath());
  return f;
}

// 10 observations: 2 beacons, a goal centre and 2 posts, 5 line points.
void observationsFrom(const Pose2& truth, LandmarkPercepts& landmarks, LinePointPercepts& lines) {
  landmarks.landmarks.clear();
  lines.points.clear();
  for (std::uint8_t i = 0; i < 2; ++i) {
    const Vec2 t = field().beacons[i].position;
    landmarks.landmarks.push_back({LandmarkType::Beacon, i, expectedBearing(truth, t), expectedDistance(truth, t), 0.05F, 150.0F, 1.0F});
  }
  // The goal's distances as vision gives them (centre 15 %, posts 5 %), weighed by default.
  const GoalModel& goal = field().goals[1];
  const std::pair<LandmarkType, Vec2> goalParts[] = {{LandmarkType::GoalCenter, goal.center()},
                                                     {LandmarkType::GoalPostLeft, goal.leftPost()},
                                                     {LandmarkType::GoalPostRight, goal.rightPost()}};
  for (const auto& [type, at] : goalParts) {
    const float d = expectedDistance(truth, at);
    landmarks.landmarks.push_back({type, 1, expectedBearing(truth, at), d, 0.05F,
                                   (type == LandmarkType::GoalCenter ? 0.15F : 0.05F) * d, 1.0F});
  }
  for (int k = 0; k < 5; ++k) lines.points.push_back({300.0F + 100.0F * static_cast<float>(k), -truth.y + 1800.0F});
}

// Args: particles, and whether goals' distances are weighed (1, the default; 0: bearing only, as
// a baseline in the same run).
void BM_SelfLocalisationUpdate(benchmark::State& state) {
  LocalisationParams params;
  params.particles = static_cast<int>(state.range(0));
  if (state.range(1) == 0) params.goalDistanceSigmaFraction = 0.0F;
  SelfLocalisation loc(field(), params, 1);
  LandmarkPercepts landmarks;
  LinePointPercepts lines;
  observationsFrom({1000.0F, 500.0F, 0.2F}, landmarks, lines);
  const auto resetsBefore = loc.resetParticles();
  for (auto _ : state) {
    loc.predict({10.0F, 0.0F, 0.01F});
    loc.update(landmarks, lines);
    benchmark::DoNotOptimize(loc.estimate());
  }
  // Particles drawn anew per update: the reset path (pair poses, poses from observations) costs
  // more than the weighting, so a change to the models can move the time through it.
  state.counters["resets_per_update"] =
      benchmark::Counter(static_cast<double>(loc.resetParticles() - resetsBefore), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_SelfLocalisationUpdate)->Args({200, 1})->Args({200, 0})->Args({500, 1})->Args({500, 0});

void BM_BallTrackerUpdate(benchmark::State& state) {
  const auto method = static_cast<BallMethod>(state.range(0));
  BallTrackerParams params;
  params.samples = static_cast<int>(state.range(1));
  auto tracker = makeBallTracker(method, params, 1);
  std::int64_t frame = 0;
  for (auto _ : state) {
    const Vec2 obs{800.0F - 40.0F * static_cast<float>(frame % 40), 1300.0F};
    benchmark::DoNotOptimize(tracker->update(&obs, frame++));
  }
  state.SetLabel(std::string(ballMethodName(method)));
}
BENCHMARK(BM_BallTrackerUpdate)
    ->Args({static_cast<int>(BallMethod::TwoSets), 150})
    ->Args({static_cast<int>(BallMethod::TwoSets), 300})
    ->Args({static_cast<int>(BallMethod::TwoSets), 500})
    ->Args({static_cast<int>(BallMethod::PositionOnly), 300})
    ->Args({static_cast<int>(BallMethod::PositionVelocity), 300})
    ->Args({static_cast<int>(BallMethod::Kalman), 0});
}  // namespace

BENCHMARK_MAIN();
