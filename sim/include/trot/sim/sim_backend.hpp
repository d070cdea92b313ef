#pragma once
// The "sim" HAL backend: one robot in a simulated World. Standalone (trot-firmware --backend
// sim) it owns a world with itself and the ball and steps it; in a match many backends share one
// world, which the match steps once per motion step after every robot has run.
#include <memory>
#include <vector>

#include "trot/hal/paced_backend.hpp"
#include "trot/hal/simple_devices.hpp"
#include "trot/hal/udp_network.hpp"
#include "trot/sim/memory_network.hpp"
#include "trot/sim/renderer.hpp"
#include "trot/sim/world.hpp"

namespace trot::sim {

// Failures a test can switch on (PX4's `failure` command).
struct Failures {
  enum class Camera : std::uint8_t { Ok, Off, Stuck, Noisy } camera = Camera::Ok;
  int stuckJoint = -1;  // index of a joint that no longer follows its target
  bool fallen = false;  // tipped over: the body stops, the IMU sees gravity sideways
};

class SimBackend final : public hal::PacedBackend {
 public:
  // Standalone: its own world with one robot at the given place.
  SimBackend(const hal::BackendOptions& options, const FieldModel& field);
  // Shared: robot `robot` of `world`; the caller steps the world.
  SimBackend(const hal::BackendOptions& options, World& world, int robot, PacketRouter* router);
  std::string_view name() const override { return "sim"; }
  hal::Imu& imu() override { return imu_; }
  hal::DistanceSensors& distanceSensors() override { return psd_; }
  hal::Buttons& buttons() override { return buttons_; }
  hal::Leds& leds() override { return leds_; }
  // A standalone robot in real time is on the host's network (UDP on network.bind_address, as a
  // robot is: a GameController or a flood can reach it); in lockstep, and in a shared world, it
  // has the in-memory network only, so that one seed gives one run.
  hal::Network& network() override { return udp_ != nullptr ? static_cast<hal::Network&>(*udp_) : network_; }
  hal::Microphones& microphones() override { return microphones_; }

  MemoryNetwork& memoryNetwork() { return network_; }
  World& world() { return *world_; }
  int robotIndex() const { return robot_; }
  void setButtons(const hal::ButtonState& state) { buttons_.set(state); }
  void setFailures(const Failures& failures);
  const Failures& failures() const { return failures_; }
  const VisibleObjects& lastVisible() const { return visible_; }
  const std::vector<std::uint8_t>& lastLabels() const { return labels_; }
  std::uint64_t framesRendered() const { return frames_; }
  hal::TimeNs renderCostNs() const { return renderCost_; }
  // Frames whose ground came from the still camera's store (Renderer::groundReuses).
  std::uint64_t groundReuses() const { return renderer_.groundReuses(); }

 private:
  void simulateStep(hal::TimeNs now, const hal::JointTargets& targets, hal::JointSensorFrame& sensors) override;
  void renderFrame(hal::TimeNs now, std::uint8_t* yuyv, std::uint16_t& width, std::uint16_t& height) override;
  // Fills and queues the microphones' blocks that ended by `now`.
  void hear(hal::TimeNs now);

  std::unique_ptr<World> ownWorld_;
  World* world_;
  int robot_;
  Renderer renderer_;
  Rng rng_;
  Failures failures_{};
  std::vector<std::uint8_t> labels_;
  std::vector<std::uint8_t> lastImage_;
  VisibleObjects visible_{};
  std::uint64_t frames_ = 0;
  hal::TimeNs renderCost_ = 0;
  hal::HeldImu imu_;
  hal::HeldDistanceSensors psd_;
  hal::HeldButtons buttons_;
  hal::HeldLeds leds_;
  MemoryNetwork network_;
  std::unique_ptr<hal::UdpNetwork> udp_;
  hal::AudioQueue microphones_;
  Rng audioRng_;
  hal::AudioBlock block_{};
  std::uint64_t blocks_ = 0;
  std::array<float, hal::kJointCount> anglesAtBlock_{};
};

}  // namespace trot::sim
