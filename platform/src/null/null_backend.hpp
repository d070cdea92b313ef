#pragma once
#include "trot/hal/paced_backend.hpp"
#include "trot/hal/simple_devices.hpp"
#include "trot/hal/udp_network.hpp"

namespace trot::hal {

// A robot with no world: joints follow their targets at once, the camera shows a flat grey
// frame, the IMU reads gravity. For tests of the runtime itself.
class NullBackend final : public PacedBackend {
 public:
  explicit NullBackend(const BackendOptions& options);
  std::string_view name() const override { return "null"; }
  Imu& imu() override { return imu_; }
  DistanceSensors& distanceSensors() override { return psd_; }
  Buttons& buttons() override { return buttons_; }
  Leds& leds() override { return leds_; }
  Network& network() override { return network_; }
  // No world, no sound: the queue stays empty.
  Microphones& microphones() override { return microphones_; }

 private:
  void simulateStep(TimeNs now, const JointTargets& targets, JointSensorFrame& sensors) override;
  void renderFrame(TimeNs now, std::uint8_t* yuyv, std::uint16_t& width, std::uint16_t& height) override;

  HeldImu imu_;
  HeldDistanceSensors psd_;
  HeldButtons buttons_;
  HeldLeds leds_;
  NullNetwork network_;
  AudioQueue microphones_;
};

}  // namespace trot::hal
