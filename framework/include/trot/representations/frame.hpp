#pragma once
// What the loops bring in from the HAL each cycle.
#include <array>
#include <cstdint>

#include "trot/framework/fields.hpp"
#include "trot/framework/representation.hpp"
#include "trot/hal/types.hpp"

namespace trot {

struct FrameInfo {
  TROT_REPRESENTATION(FrameInfo);
  hal::TimeNs time = 0;  // HAL clock at the start of the cycle
  hal::TimeNs frameTimestamp = 0;
  std::uint64_t cycle = 0;
  TROT_FIELDS(time, frameTimestamp, cycle)
};

// The camera frame of this cognition cycle. The pixels belong to the HAL (or to the log reader
// in replay) and stay valid for the cycle.
struct CameraImage {
  TROT_REPRESENTATION(CameraImage);
  const std::uint8_t* yuyv = nullptr;
  std::uint16_t width = 0;
  std::uint16_t height = 0;
  hal::TimeNs timestamp = 0;
  std::uint64_t sequence = 0;
  // The cycle log keeps this image (live: this cycle writes it; replay: it was read from the
  // log): ImageStatistics then checksums every pixel.
  bool recorded = false;
  // Y, U, V of pixel (x, y) from the YUYV layout.
  std::uint8_t y(int x, int row) const {
    return yuyv[(static_cast<std::size_t>(row) * width + static_cast<std::size_t>(x)) * 2];
  }
  std::uint8_t u(int x, int row) const {
    return yuyv[(static_cast<std::size_t>(row) * width + static_cast<std::size_t>(x & ~1)) * 2 + 1];
  }
  std::uint8_t v(int x, int row) const {
    return yuyv[(static_cast<std::size_t>(row) * width + static_cast<std::size_t>(x | 1)) * 2 + 1];
  }
};

// The latest joint sensor frame, as cognition sees it (handed over by motion).
struct JointAngles {
  TROT_REPRESENTATION(JointAngles);
  std::array<float, hal::kJointCount> angles{};
  std::array<float, hal::kJointCount> targets{};    // what motion commanded in that cycle
  std::array<float, hal::kJointCount> stiffness{};  // and how hard
  hal::TimeNs timestamp = 0;
  TROT_FIELDS(angles, targets, stiffness, timestamp)
};

struct InertialData {
  TROT_REPRESENTATION(InertialData);
  std::array<float, 3> acceleration{};
  std::array<float, 3> gyro{};
  TROT_FIELDS(acceleration, gyro)
};

struct DistanceData {
  TROT_REPRESENTATION(DistanceData);
  float chestMm = 0.0F;
  float headMm = 0.0F;
  bool chestValid = false;
  bool headValid = false;
  TROT_FIELDS(chestMm, headMm, chestValid, headValid)
};

struct ButtonInput {
  TROT_REPRESENTATION(ButtonInput);
  std::array<bool, hal::kButtonCount> pressed{};
  TROT_FIELDS(pressed)
};

// A cheap summary of the image, written by the foundation's image statistics stage. `fingerprint`
// samples the image every frame (the frozen-camera check); `checksum`, a CRC-32 of every pixel
// when the cycle log records the image (0 otherwise), makes a logged cycle's outputs depend on
// every pixel, which the replay check relies on.
struct ImageSummary {
  TROT_REPRESENTATION(ImageSummary);
  std::uint32_t meanY = 0;
  std::uint32_t meanU = 0;
  std::uint32_t meanV = 0;
  std::uint32_t fingerprint = 0;
  std::uint32_t checksum = 0;
  TROT_FIELDS(meanY, meanU, meanV, fingerprint, checksum)
};

}  // namespace trot
