// Speed of the onboard vision against its two references, in one binary and one run:
//   LookupPass      one table lookup per pixel, storing the mask (the memory limit);
//   Segmentation    classify + run-length encode + union-find merge + blob statistics;
//   Pipeline        segmentation + recognition (ball, beacons, goals, players, line points);
//   OpenCvBaseline  lookup into one mask per colour, then cv::connectedComponentsWithStats per
//                   colour (8-connected, CCL_BBDT).
// Frames: a synthetic field scene (carpet, lines, ball, beacon, goal, a robot) with sensor
// noise, at 208x160 and 640x480; the table is learnt from the scene's own labels, as
// `trot colortable train` would.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "trot/util/rng.hpp"
#include "trot/vision/camera_model.hpp"
#include "trot/vision/color_learning.hpp"
#include "trot/vision/recognition.hpp"
#include "trot/vision/segmentation.hpp"

namespace {
using trot::SymbolicColor;
using namespace trot::vision;

struct Yuv {
  double y, u, v;
};
// Mean YUV of each colour under the default light (code order).
constexpr std::array<Yuv, 10> kMean = {{{150, 128, 128},
                                        {220, 128, 128},
                                        {95, 105, 110},
                                        {40, 160, 115},
                                        {120, 165, 90},
                                        {135, 80, 190},
                                        {180, 50, 150},
                                        {85, 110, 195},
                                        {160, 135, 175},
                                        {25, 128, 128}}};

struct Scene {
  int width;
  int height;
  std::vector<std::uint8_t> labels;
  std::vector<std::uint8_t> yuv;  // 3 bytes per pixel
  std::vector<std::uint8_t> yuyv;
  ColorTable table;

  Scene(int w, int h) : width(w), height(h), labels(static_cast<std::size_t>(w * h)), yuv(labels.size() * 3) {
    const double s = w / 208.0;
    const auto rect = [&](double x0, double y0, double x1, double y1, SymbolicColor c) {
      for (int y = std::max(0, static_cast<int>(y0 * s)); y < std::min(h, static_cast<int>(y1 * s)); ++y)
        for (int x = std::max(0, static_cast<int>(x0 * s)); x < std::min(w, static_cast<int>(x1 * s)); ++x)
          labels[static_cast<std::size_t>(y * w + x)] = static_cast<std::uint8_t>(c);
    };
    const auto disc = [&](double cx, double cy, double r, SymbolicColor c) {
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          if (std::hypot(x / s - cx, y / s - cy) <= r) labels[static_cast<std::size_t>(y * w + x)] = static_cast<std::uint8_t>(c);
    };
    rect(0, 70, 208, 160, SymbolicColor::Green);
    rect(0, 118, 208, 121, SymbolicColor::White);       // a field line
    rect(150, 70, 153, 160, SymbolicColor::White);      // and one across
    disc(100, 120, 9, SymbolicColor::Orange);           // the ball
    rect(20, 20, 30, 35, SymbolicColor::Pink);          // a beacon
    rect(20, 35, 30, 50, SymbolicColor::Yellow);
    rect(20, 50, 30, 75, SymbolicColor::White);
    rect(120, 45, 200, 74, SymbolicColor::LightBlue);   // a goal
    rect(50, 60, 90, 95, SymbolicColor::White);         // a robot with a red uniform
    rect(62, 68, 78, 82, SymbolicColor::Red);
    trot::Rng rng(7);
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const Yuv& m = kMean[labels[i]];
      const auto clamp = [](double v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0)); };
      yuv[i * 3] = clamp(m.y + rng.normal(0.0, 6.0));
      yuv[i * 3 + 1] = clamp(m.u + rng.normal(0.0, 4.0));
      yuv[i * 3 + 2] = clamp(m.v + rng.normal(0.0, 4.0));
    }
    for (std::size_t i = 0; i < labels.size(); i += 2) {
      yuyv.push_back(yuv[i * 3]);
      yuyv.push_back(static_cast<std::uint8_t>((yuv[i * 3 + 1] + yuv[i * 3 + 4] + 1) / 2));
      yuyv.push_back(yuv[i * 3 + 3]);
      yuyv.push_back(static_cast<std::uint8_t>((yuv[i * 3 + 2] + yuv[i * 3 + 5] + 1) / 2));
    }
    ColorSamples samples;
    samples.addImage(yuv.data(), labels.data(), labels.size());
    table = learnColorTable(samples, LearningParameters{});
  }
};

const Scene& scene(int w) {
  static const Scene small(208, 160);
  static const Scene large(640, 480);
  return w == 208 ? small : large;
}

void LookupPass(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  std::vector<ColorMask> out(static_cast<std::size_t>(s.width * s.height));
  for (auto _ : state) {
    classifyImage(s.yuyv.data(), s.width, s.height, s.table, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}

void Segmentation(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  Segmenter segmenter;
  for (auto _ : state) {
    segmenter.segment(s.yuyv.data(), s.width, s.height, s.table);
    benchmark::DoNotOptimize(segmenter.blobCount());
  }
  state.counters["runs"] = static_cast<double>(segmenter.runCount());
  state.counters["blobs"] = static_cast<double>(segmenter.blobCount());
}

void Pipeline(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  Segmenter segmenter;
  Recognizer recognizer;
  VisionResult result;
  CameraModel camera(CameraIntrinsics{}, cameraPoseFromAngles(250.0F, 0.0F, 0.0F));
  for (auto _ : state) {
    camera.setImageSize(s.width, s.height);
    segmenter.segment(s.yuyv.data(), s.width, s.height, s.table, skyLineRow(camera, recognizer.parameters()));
    recognizer.recognize(segmenter, s.yuyv.data(), s.table, camera, result);
    benchmark::DoNotOptimize(result.ball.seen);
  }
  state.counters["ball"] = result.ball.seen ? 1.0 : 0.0;
  state.counters["objects"] = static_cast<double>(result.objects.size());
}

void OpenCvBaseline(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  std::array<cv::Mat, trot::kSymbolicColorCount + 1> masks;
  for (auto& m : masks) m = cv::Mat::zeros(s.height, s.width, CV_8UC1);
  cv::Mat labels;
  cv::Mat stats;
  cv::Mat centroids;
  const ColorMask* cells = s.table.data();
  int components = 0;
  for (auto _ : state) {
    std::array<bool, trot::kSymbolicColorCount + 1> present{};
    std::array<std::uint8_t*, trot::kSymbolicColorCount + 1> rows{};
    for (std::size_t c = 1; c <= trot::kSymbolicColorCount; ++c) rows[c] = masks[c].data;
    const std::uint8_t* p = s.yuyv.data();
    for (std::size_t i = 0; i < static_cast<std::size_t>(s.width * s.height); i += 2, p += 4) {
      const std::size_t uv = (static_cast<std::size_t>(p[1] >> 2) << 6) | (p[3] >> 2);
      const ColorMask m0 = cells[(static_cast<std::size_t>(p[0] >> 2) << 12) | uv];
      const ColorMask m1 = cells[(static_cast<std::size_t>(p[2] >> 2) << 12) | uv];
      for (std::size_t c = 1; c <= trot::kSymbolicColorCount; ++c) {
        const auto bit = static_cast<ColorMask>(1U << (c - 1));
        rows[c][i] = (m0 & bit) != 0 ? 255 : 0;
        rows[c][i + 1] = (m1 & bit) != 0 ? 255 : 0;
        present[c] = present[c] || ((m0 | m1) & bit) != 0;
      }
    }
    components = 0;
    for (std::size_t c = 1; c <= trot::kSymbolicColorCount; ++c)
      if (present[c]) components += cv::connectedComponentsWithStats(masks[c], labels, stats, centroids, 8, CV_32S, cv::CCL_BBDT) - 1;
    benchmark::DoNotOptimize(components);
  }
  state.counters["blobs"] = components;
}

BENCHMARK(LookupPass)->Arg(208)->Arg(640)->Unit(benchmark::kMicrosecond);
BENCHMARK(Segmentation)->Arg(208)->Arg(640)->Unit(benchmark::kMicrosecond);
BENCHMARK(Pipeline)->Arg(208)->Arg(640)->Unit(benchmark::kMicrosecond);
BENCHMARK(OpenCvBaseline)->Arg(208)->Arg(640)->Unit(benchmark::kMicrosecond);
}  // namespace

BENCHMARK_MAIN();
