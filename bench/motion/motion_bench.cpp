// One motion step (5 ms budget): walking, keyframe playback and the whole engine, against the
// bare cost of four leg IK solutions measured in the same run.
#include <benchmark/benchmark.h>

#include <cstring>

#include "../../tests/support/motion_fixture.hpp"
#include "trot/motion/motion_engine.hpp"

namespace {
using namespace trot::motion;
using trot::testing::motionLibrary;
using trot::testing::robotModel;

void BM_FourLegIk(benchmark::State& state) {
  const WalkEngine walk(robotModel(), WalkParameters{});
  const auto feet = footPositions(robotModel(), walk.standPose());
  for (auto _ : state) {
    for (Leg leg : kLegs) benchmark::DoNotOptimize(legIk(robotModel(), leg, feet[legIndex(leg)]));
  }
}
BENCHMARK(BM_FourLegIk);

void BM_WalkStep(benchmark::State& state) {
  WalkEngine walk(robotModel(), WalkParameters{});
  JointArray angles = walk.standPose();
  const trot::Pose2 request{200.0F, 50.0F, 0.5F};
  for (auto _ : state) {
    walk.step(request, 0.005F, angles);
    benchmark::DoNotOptimize(angles);
  }
}
BENCHMARK(BM_WalkStep);

void BM_EngineWalking(benchmark::State& state) {
  MotionEngine engine(robotModel(), motionLibrary(), MotionControlParameters{});
  trot::MotionRequest request;
  request.kind = trot::MotionKind::Walk;
  request.walk = {200.0F, 50.0F, 0.5F};
  request.head.mode = trot::HeadMode::LookAtRobotPoint;
  request.head.target = {600.0F, 100.0F};
  MotionOutput out;
  JointArray sensors = engine.standPose();
  for (auto _ : state) {
    engine.step(request, sensors, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_EngineWalking);

void BM_EngineKeyframePlayback(benchmark::State& state) {
  MotionEngine engine(robotModel(), motionLibrary(), MotionControlParameters{});
  trot::MotionRequest shot;
  shot.kind = trot::MotionKind::Keyframe;
  std::strncpy(shot.motion.data(), "shot_fl_left", shot.motion.size() - 1);
  trot::MotionRequest stand;
  MotionOutput out;
  JointArray sensors = engine.standPose();
  int i = 0;
  for (auto _ : state) {
    // Alternate so most steps play the motion; a stand request re-arms the rising edge.
    engine.step((++i % 400) == 0 ? stand : shot, sensors, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_EngineKeyframePlayback);

void BM_KeyframePoseAt(benchmark::State& state) {
  const KeyframeMotion* m = motionLibrary().find("shot_fl_left");
  const JointArray start = WalkEngine(robotModel(), WalkParameters{}).standPose();
  int step = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m->poseAt(step, start));
    step = (step + 1) % m->totalSteps;
  }
}
BENCHMARK(BM_KeyframePoseAt);

}  // namespace

BENCHMARK_MAIN();
