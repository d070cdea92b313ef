#pragma once
#include "trot/hal/paced_backend.hpp"
#include "trot/hal/simple_devices.hpp"
#include "trot/hal/udp_network.hpp"
#include "trot/util/rng.hpp"

namespace trot::hal {

// The foundation's stand-in world (issue 2): one robot standing on green carpet. Joints follow
// their targets through a first-order servo lag; the camera sees carpet below the horizon its
// head tilt implies and a wall above, with seeded sensor noise. The full simulator replaces it.
class MinimalSimBackend final : public PacedBackend {
 public:
  explicit MinimalSimBackend(const BackendOptions& options);
  std::string_view name() const override { return "sim"; }
  Imu& imu() override { return imu_; }
  DistanceSensors& distanceSensors() override { return psd_; }
  Buttons& buttons() override { return buttons_; }
  Leds& leds() override { return leds_; }
  Network& network() override { return network_; }

 private:
  void simulateStep(TimeNs now, const JointTargets& targets, JointSensorFrame& sensors) override;
  void renderFrame(TimeNs now, std::uint8_t* yuyv, std::uint16_t& width, std::uint16_t& height) override;

  Rng rng_;
  std::array<float, kJointCount> angles_{};
  HeldImu imu_;
  HeldDistanceSensors psd_;
  HeldButtons buttons_;
  HeldLeds leds_;
  NullNetwork network_;
};

}  // namespace trot::hal
