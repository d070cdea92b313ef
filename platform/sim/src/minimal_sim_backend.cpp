#include "minimal_sim_backend.hpp"

#include <algorithm>
#include <cmath>

namespace trot::hal {
namespace {
constexpr float kServoTimeConstantS = 0.03F;
constexpr float kVerticalFovRad = 45.2F * 3.14159265F / 180.0F;
std::uint8_t clampByte(double v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0)); }
}  // namespace

MinimalSimBackend::MinimalSimBackend(const BackendOptions& options) : PacedBackend(options), rng_(options.seed) {
  ImuSample gravity;
  gravity.acceleration = {0.0F, 0.0F, 9.81F};
  imu_.set(gravity);
}

void MinimalSimBackend::simulateStep(TimeNs now, const JointTargets& targets, JointSensorFrame& sensors) {
  const float dt = static_cast<float>(options().motionPeriod) * 1e-9F;
  const float alpha = 1.0F - std::exp(-dt / kServoTimeConstantS);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const float stiffness = std::clamp(targets.stiffness[j], 0.0F, 1.0F);
    angles_[j] += alpha * stiffness * (targets.angles[j] - angles_[j]);
    sensors.angles[j] = angles_[j] + rng_.normalf(0.0F, 0.002F);  // encoder noise
  }
  ImuSample imu;
  imu.acceleration = {rng_.normalf(0.0F, 0.05F), rng_.normalf(0.0F, 0.05F), 9.81F + rng_.normalf(0.0F, 0.05F)};
  imu.timestamp = now;
  imu_.set(imu);
  PsdSample psd;
  psd.chestMm = 900.0F + rng_.normalf(0.0F, 5.0F);
  psd.headMm = 900.0F + rng_.normalf(0.0F, 5.0F);
  psd.chestValid = psd.headValid = true;
  psd.timestamp = now;
  psd_.set(psd);
}

void MinimalSimBackend::renderFrame(TimeNs /*now*/, std::uint8_t* yuyv, std::uint16_t& width, std::uint16_t& height) {
  width = 208;
  height = 160;
  // Camera pitch from head tilt and nod; the horizon sits where the pitch puts eye level.
  const float pitch = -(angles_[static_cast<std::size_t>(Joint::HeadTilt)] +
                        angles_[static_cast<std::size_t>(Joint::HeadNod)]);
  const float focal = static_cast<float>(height) / 2.0F / std::tan(kVerticalFovRad / 2.0F);
  const float horizonRow = static_cast<float>(height) / 2.0F - focal * std::tan(pitch);
  for (std::uint16_t y = 0; y < height; ++y) {
    const bool carpet = static_cast<float>(y) > horizonRow;
    // Light falls off towards the image bottom (nearer carpet under the robot's shadow).
    const double shade = carpet ? 1.0 - 0.25 * static_cast<double>(y) / height : 1.0;
    const double baseY = carpet ? 110.0 * shade : 170.0;
    const double baseU = carpet ? 100.0 : 128.0;
    const double baseV = carpet ? 105.0 : 128.0;
    std::uint8_t* row = yuyv + std::size_t{y} * width * 2;
    for (std::uint16_t x = 0; x < width; x += 2) {
      row[2 * x] = clampByte(baseY + rng_.normal(0.0, 3.0));
      row[2 * x + 1] = clampByte(baseU + rng_.normal(0.0, 2.0));
      row[2 * x + 2] = clampByte(baseY + rng_.normal(0.0, 3.0));
      row[2 * x + 3] = clampByte(baseV + rng_.normal(0.0, 2.0));
    }
  }
}

}  // namespace trot::hal
