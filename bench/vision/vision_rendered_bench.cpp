// The speed aim on rendered frames: one lookup pass against segmentation and the whole pipeline
// on 16 frames of the simulator's renderer at 208x160, the camera somewhere on the field with
// the ball in front of it most of the time and up to three robots, in one run. Arg 0: the
// simulator's own venue (the shipped table's); arg 1: data/venues/hall_b.yaml. Each venue's
// table is learnt from its own frames with negative samples, as `trot colortable train
// --negatives` would.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "trot/sim/renderer.hpp"
#include "trot/sim/venue.hpp"
#include "trot/util/rng.hpp"
#include "trot/vision/camera_model.hpp"
#include "trot/vision/color_learning.hpp"
#include "trot/vision/recognition.hpp"
#include "trot/vision/segmentation.hpp"

namespace {
using namespace trot::vision;
constexpr int kWidth = 208;
constexpr int kHeight = 160;
constexpr int kFrames = 16;
constexpr double kPi = std::numbers::pi;

struct RenderedFrame {
  std::vector<std::uint8_t> yuyv = std::vector<std::uint8_t>(kWidth * kHeight * 2);
  std::vector<std::uint8_t> labels = std::vector<std::uint8_t>(kWidth * kHeight);
  CameraModel camera{CameraIntrinsics{}, cameraPoseFromAngles(250.0F, 0.0F, 0.0F)};
};

struct RenderedSet {
  std::vector<RenderedFrame> frames = std::vector<RenderedFrame>(kFrames);
  ColorTable table;

  explicit RenderedSet(const trot::sim::Venue& venue) {
    const trot::FieldModel field = trot::loadField(trot::defaultFieldPath());
    trot::sim::Renderer renderer(field, venue.render, 5);
    trot::Rng rng(11);
    ColorSamples samples;
    for (auto& f : frames) {
      const double x = rng.uniform(-2500.0, 2500.0), y = rng.uniform(-1600.0, 1600.0);
      const double yaw = rng.uniform(-kPi, kPi), pitch = rng.uniform(0.0, 0.5), z = rng.uniform(160.0, 260.0);
      trot::sim::Scene scene;
      const double d = rng.uniform(200.0, 3000.0), a = yaw + rng.uniform(-0.4, 0.4);
      scene.ballX = std::clamp(x + d * std::cos(a), -2700.0, 2700.0);
      scene.ballY = std::clamp(y + d * std::sin(a), -1800.0, 1800.0);
      const std::size_t robots = rng.below(4);
      for (std::size_t r = 0; r < robots; ++r)
        scene.robots[r] = {rng.uniform(-2500.0, 2500.0), rng.uniform(-1600.0, 1600.0), rng.uniform(-kPi, kPi),
                           rng.chance(0.5) ? trot::sim::Uniform::Red : trot::sim::Uniform::Blue, true};
      trot::sim::VisibleObjects visible;
      renderer.render(scene, trot::sim::cameraLookingAt(x, y, z, yaw, pitch), f.yuyv.data(), f.labels.data(), visible);
      f.camera =
          CameraModel(CameraIntrinsics{}, cameraPoseFromAngles(static_cast<float>(z), static_cast<float>(pitch), 0.0F));
      const std::vector<std::uint8_t> yuv = yuyvToYuv(f.yuyv.data(), f.labels.size());
      samples.addImage(yuv.data(), f.labels.data(), f.labels.size(), true);
    }
    table = learnColorTable(samples, LearningParameters{});
  }
};

const RenderedSet& renderedSet(std::int64_t venue) {
  static const RenderedSet own(trot::sim::defaultVenue());
  static const RenderedSet hallB(trot::sim::loadVenue(std::string(TROT_SOURCE_DIR) + "/data/venues/hall_b.yaml"));
  return venue == 0 ? own : hallB;
}

void RenderedLookupPass(benchmark::State& state) {
  const RenderedSet& s = renderedSet(state.range(0));
  std::vector<ColorMask> out(static_cast<std::size_t>(kWidth * kHeight));
  std::size_t i = 0;
  for (auto _ : state) {
    classifyImage(s.frames[i].yuyv.data(), kWidth, kHeight, s.table, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = (i + 1) % s.frames.size();
  }
}

void RenderedSegmentation(benchmark::State& state) {
  const RenderedSet& s = renderedSet(state.range(0));
  Segmenter segmenter;
  Recognizer recognizer;
  std::size_t i = 0;
  for (auto _ : state) {
    const RenderedFrame& f = s.frames[i];
    segmenter.segment(f.yuyv.data(), kWidth, kHeight, s.table, skyLineRow(f.camera, recognizer.parameters()));
    benchmark::DoNotOptimize(segmenter.blobCount());
    i = (i + 1) % s.frames.size();
  }
}

void RenderedPipeline(benchmark::State& state) {
  const RenderedSet& s = renderedSet(state.range(0));
  Segmenter segmenter;
  Recognizer recognizer;
  VisionResult result;
  std::size_t i = 0;
  int balls = 0;
  for (auto _ : state) {
    const RenderedFrame& f = s.frames[i];
    segmenter.segment(f.yuyv.data(), kWidth, kHeight, s.table, skyLineRow(f.camera, recognizer.parameters()));
    recognizer.recognize(segmenter, f.yuyv.data(), s.table, f.camera, result);
    benchmark::DoNotOptimize(result.ball.seen);
    balls += result.ball.seen ? 1 : 0;
    i = (i + 1) % s.frames.size();
  }
  state.counters["ball_share"] = static_cast<double>(balls) / static_cast<double>(state.iterations());
}

BENCHMARK(RenderedLookupPass)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(RenderedSegmentation)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(RenderedPipeline)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
}  // namespace
