// Simulator speed: one camera frame (208x160 YUYV + labels), one physics step of the 4-vs-4
// world, and one lockstep step of a robot's whole firmware over the sim backend.
// BM_RenderCarpetAndBall and BM_RenderCarpetAndBallReference draw the same view (the carpet and
// the ball, without noise) with the renderer and with the per-pixel reference of its maths
// (tests/support/reference_renderer.hpp): measured in the same run, their ratio is the per-row
// renderer's speed-up over one ray per pixel.
#include <benchmark/benchmark.h>

#include <optional>
#include <vector>

#include "../../tests/support/reference_renderer.hpp"
#include "trot/firmware/config_schema.hpp"
#include "trot/firmware/runtime.hpp"
#include "trot/sim/referee.hpp"
#include "trot/sim/renderer.hpp"
#include "trot/sim/sim_backend.hpp"
#include "trot/sim/world.hpp"

using namespace trot;
using namespace trot::sim;

namespace {
void fillTeams(World& world) {
  for (Uniform t : {Uniform::Red, Uniform::Blue})
    for (int p = 1; p <= 4; ++p) {
      double x = 0, y = 0, th = 0;
      Referee::kickoffPose(world.field(), Referee::firstHalfOwnGoalSign(t), p, t == Uniform::Red, x, y, th);
      world.addRobot(t, p, x, y, th);
    }
}

// A camera at a forward's kick-off place looking over the opponents' half: goal, beacons, robots.
// A match view (goal, beacons, 7 robots, ball) from a camera that moves between frames (the
// still camera's reuse off); pitch 0.2 down, or level (range(0) = 1: the upper half is the hall).
void renderFrames(benchmark::State& state, bool still) {
  const FieldModel field = loadField(defaultFieldPath());
  World world(field, WorldOptions{}, 1);
  fillTeams(world);
  world.placeBall(600.0, 100.0);
  RenderOptions options;
  options.reuseStillGround = still;
  Renderer renderer(field, options, 1);
  std::vector<std::uint8_t> yuyv(208 * 160 * 2), labels(208 * 160);
  VisibleObjects visible;
  const CameraView camera = cameraLookingAt(-300.0, 0.0, 250.0, 0.0, state.range(0) == 1 ? 0.0 : 0.2);
  const Scene& scene = world.scene(3);
  for (auto _ : state) {
    renderer.render(scene, camera, yuyv.data(), labels.data(), visible);
    benchmark::DoNotOptimize(yuyv.data());
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_RenderFrame(benchmark::State& state) { renderFrames(state, false); }
BENCHMARK(BM_RenderFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
// The same views from a camera that stands still: the ground comes from the store.
void BM_RenderFrameStill(benchmark::State& state) { renderFrames(state, true); }
BENCHMARK(BM_RenderFrameStill)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Looking down at the ball before the centre circle: nothing else in view.
const CameraView kCarpetView = cameraLookingAt(-300.0, 100.0, 250.0, 0.3, 0.6);
constexpr std::array<double, 3> kBall{100.0, 150.0, 40.0};

void BM_RenderCarpetAndBall(benchmark::State& state) {
  const FieldModel field = loadField(defaultFieldPath());
  RenderOptions options;
  options.noiseY = options.noiseUV = 0.0;
  Renderer renderer(field, options, 1);
  Scene scene;
  scene.ballX = kBall[0];
  scene.ballY = kBall[1];
  reference::Image image(kCarpetView);
  for (auto _ : state) {
    reference::render(renderer, scene, kCarpetView, image);
    benchmark::DoNotOptimize(image.yuyv.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RenderCarpetAndBall)->Unit(benchmark::kMicrosecond);

void BM_RenderCarpetAndBallReference(benchmark::State& state) {
  const FieldModel field = loadField(defaultFieldPath());
  const reference::PixelReference maths(field, RenderOptions{}.lightingVariation);
  reference::Image image(kCarpetView);
  std::vector<std::uint8_t> ambiguous;
  for (auto _ : state) {
    reference::renderCarpetAndBall(maths, kCarpetView, kBall, true, image, ambiguous);
    benchmark::DoNotOptimize(image.yuyv.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RenderCarpetAndBallReference)->Unit(benchmark::kMicrosecond);

void BM_WorldStep8Robots(benchmark::State& state) {
  World world(loadField(defaultFieldPath()), WorldOptions{}, 1);
  fillTeams(world);
  for (auto _ : state) world.step(0.005);
}
BENCHMARK(BM_WorldStep8Robots)->Unit(benchmark::kMicrosecond);

// One robot: 8 motion steps and one cognition cycle, i.e. 40 ms of robot time, with rendering.
void BM_FirmwareOverSim40ms(benchmark::State& state) {
  const ConfigSchema schema = firmware::makeConfigSchema();
  Config config(schema);
  config.applyOverride("log.level=warn");
  hal::BackendOptions options;
  options.lockstep = true;
  SimBackend backend(options, loadField(defaultFieldPath()));
  firmware::Runtime runtime(config, backend, firmware::RuntimeOptions{});
  for (auto _ : state) runtime.runLockstep(runtime.cognitionCycles() + 1);
}
BENCHMARK(BM_FirmwareOverSim40ms)->Unit(benchmark::kMicrosecond);
}  // namespace

BENCHMARK_MAIN();
