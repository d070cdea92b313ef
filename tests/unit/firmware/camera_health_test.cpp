// The frozen-camera check on ImageStatistics' sampled fingerprint: rendered frames of a scene that
// does not move still differ by their sensor noise and pass; a camera that repeats its frame is
// reported; any change over a 7 by 4 pixel rectangle changes the fingerprint; the full CRC-32 is
// there exactly when the log records the image.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "../../../firmware/src/health/health_monitor.hpp"
#include "trot/firmware/config_schema.hpp"
#include "trot/framework/field_model.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/health.hpp"
#include "trot/sim/renderer.hpp"
#include "trot/util/crc32.hpp"
#include "trot/vision/image_statistics.hpp"

namespace trot {
namespace {

constexpr int kWidth = 208;
constexpr int kHeight = 160;
constexpr std::size_t kBytes = std::size_t{kWidth} * kHeight * 2;

// ImageStatistics then HealthMonitor on one blackboard, a frame at a time.
struct CameraHealth {
  ConfigSchema schema = firmware::makeConfigSchema();
  Config config{schema};
  Blackboard blackboard;
  Declarations declarations;
  std::unique_ptr<Module> statistics = vision::makeImageStatistics();
  std::unique_ptr<Module> health;
  hal::TimeNs time = 0;

  CameraHealth() {
    health = firmware::makeHealthMonitor(ModuleEnvironment{config, 1, 1, 1, ""});
    statistics->declare(declarations);
    health->declare(declarations);
    declarations.createAll(blackboard);
    statistics->start(blackboard);
    health->start(blackboard);
    blackboard.get<InertialData>().acceleration = {0.0F, 0.0F, 9.81F};
  }
  trot::CameraHealth frame(const std::uint8_t* yuyv, bool recorded = false) {
    time += 40'000'000;
    blackboard.get<FrameInfo>().time = time;
    auto& image = blackboard.get<CameraImage>();
    image = {yuyv, kWidth, kHeight, time, 0, recorded};
    statistics->run(ModuleContext(blackboard, declarations, statistics->name()));
    health->run(ModuleContext(blackboard, declarations, health->name()));
    return blackboard.get<RobotHealth>().camera;
  }
  const ImageSummary& summary() const { return blackboard.get<ImageSummary>(); }
};

// Frames of a still camera over the field, each with the renderer's fresh sensor noise.
std::vector<std::vector<std::uint8_t>> stillFrames(int count) {
  const FieldModel field = loadField(defaultFieldPath());
  sim::Renderer renderer(field, sim::RenderOptions{}, 11);
  sim::Scene scene;
  scene.ballX = 600.0;
  scene.ballY = 100.0;
  const sim::CameraView camera = sim::cameraLookingAt(0.0, 0.0, 250.0, 0.0, 0.3);
  std::vector<std::vector<std::uint8_t>> frames;
  sim::VisibleObjects visible;
  for (int i = 0; i < count; ++i) {
    frames.emplace_back(kBytes);
    renderer.render(scene, camera, frames.back().data(), nullptr, visible);
  }
  return frames;
}

TEST(CameraHealth, StillSceneWithSensorNoiseIsNotFrozen) {
  CameraHealth monitor;
  for (const auto& f : stillFrames(30)) EXPECT_EQ(monitor.frame(f.data()), trot::CameraHealth::Ok);
}

TEST(CameraHealth, RepeatedFrameIsReportedFrozenAndClears) {
  const auto frames = stillFrames(40);
  CameraHealth monitor;
  const int needed = monitor.config.getInt("health.camera_frames");
  monitor.frame(frames[0].data());
  for (int i = 1; i < needed; ++i) EXPECT_EQ(monitor.frame(frames[0].data()), trot::CameraHealth::Ok) << i;
  EXPECT_EQ(monitor.frame(frames[0].data()), trot::CameraHealth::Frozen);
  // A repeated frame copied elsewhere (as a stuck driver hands the last buffer again) is the same.
  const std::vector<std::uint8_t> copy = frames[0];
  EXPECT_EQ(monitor.frame(copy.data()), trot::CameraHealth::Frozen);
  trot::CameraHealth after = trot::CameraHealth::Frozen;
  for (std::size_t i = 1; i < frames.size(); ++i) after = monitor.frame(frames[i].data());
  EXPECT_EQ(after, trot::CameraHealth::Ok);
}

TEST(CameraHealth, FingerprintSeesEverySevenByFourPatch) {
  const std::vector<std::uint8_t> base = stillFrames(1)[0];
  const std::uint32_t original = vision::imageFingerprint(base.data(), kWidth, kHeight);
  int missed = 0;
  for (int top = 0; top + 4 <= kHeight; top += 3)
    for (int left = 0; left + 7 <= kWidth; left += 5) {
      std::vector<std::uint8_t> changed = base;
      for (int row = top; row < top + 4; ++row)
        for (int x = left; x < left + 7; ++x) {
          auto& y = changed[(static_cast<std::size_t>(row) * kWidth + static_cast<std::size_t>(x)) * 2];
          y = static_cast<std::uint8_t>(y ^ 0x10);
        }
      if (vision::imageFingerprint(changed.data(), kWidth, kHeight) == original) ++missed;
    }
  EXPECT_EQ(missed, 0);
}

TEST(CameraHealth, FullChecksumOnlyWhenTheLogRecordsTheImage) {
  const auto frames = stillFrames(2);
  CameraHealth monitor;
  monitor.frame(frames[0].data(), false);
  EXPECT_EQ(monitor.summary().checksum, 0U);
  EXPECT_NE(monitor.summary().fingerprint, 0U);
  monitor.frame(frames[1].data(), true);
  EXPECT_EQ(monitor.summary().checksum, crc32(frames[1].data(), kBytes));
  EXPECT_EQ(monitor.summary().fingerprint, vision::imageFingerprint(frames[1].data(), kWidth, kHeight));
}

}  // namespace
}  // namespace trot
