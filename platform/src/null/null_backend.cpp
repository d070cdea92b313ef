#include "null_backend.hpp"

namespace trot::hal {

NullBackend::NullBackend(const BackendOptions& options) : PacedBackend(options) {
  ImuSample gravity;
  gravity.acceleration = {0.0F, 0.0F, 9.81F};
  imu_.set(gravity);
}

void NullBackend::simulateStep(TimeNs /*now*/, const JointTargets& targets, JointSensorFrame& sensors) {
  sensors.angles = targets.angles;
}

void NullBackend::renderFrame(TimeNs /*now*/, std::uint8_t* yuyv, std::uint16_t& width, std::uint16_t& height) {
  width = 208;
  height = 160;
  const std::size_t bytes = std::size_t{width} * height * 2;
  for (std::size_t i = 0; i < bytes; ++i) yuyv[i] = 128;
}

}  // namespace trot::hal
