#pragma once
// The "bridge" HAL backend: the firmware's side of the bridge protocol. It connects to a
// hardware daemon (the robot's servo/camera daemon, or the simulator for hardware-in-the-loop
// tests), says who it is, and then exchanges numbered frames.
//
// Lockstep (the daemon says so in its Welcome): advance() answers the last Sensors frame with
// the latest joint targets, then blocks until the next Sensors frame (and the Camera frame that
// precedes it, every camera period). The daemon owns time. Real time: a reader thread takes
// frames as they come and joint targets go out as the motion loop writes them.
// Silence longer than BackendOptions::silenceTimeoutMs, a closed connection or a bad frame ends
// the session with a message naming the daemon, the frame and the reason (failure()).
#include <array>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "trot/hal/bridge_link.hpp"
#include "trot/hal/hal.hpp"
#include "trot/hal/simple_devices.hpp"
#include "trot/hal/udp_network.hpp"

namespace trot::hal {

class BridgeBackend final : public Backend, Clock, Camera, JointSensors, JointActuators, Leds {
 public:
  // Connects and completes the handshake; returns nullptr and fills error when it cannot.
  static std::unique_ptr<Backend> create(const BackendOptions& options, std::string& error);
  ~BridgeBackend() override;
  BridgeBackend(const BridgeBackend&) = delete;
  BridgeBackend& operator=(const BridgeBackend&) = delete;

  std::string_view name() const override { return "bridge"; }
  Clock& clock() override { return *this; }
  Camera& camera() override { return *this; }
  JointSensors& jointSensors() override { return *this; }
  JointActuators& jointActuators() override { return *this; }
  Imu& imu() override { return imu_; }
  DistanceSensors& distanceSensors() override { return psd_; }
  Buttons& buttons() override { return buttons_; }
  Leds& leds() override { return *this; }
  Network& network() override { return *network_; }
  Microphones& microphones() override { return microphones_; }

  bool ownsTime() const override { return lockstep_; }
  bool advance() override;
  void start() override;
  void stop() override;
  NetworkSettings networkSettings() const override { return networkSettings_; }
  bool alive() const override { return alive_.load(std::memory_order_acquire); }
  std::string failure() const override;

 private:
  BridgeBackend(const BackendOptions& options, int fd);
  bool handshake(std::string& error);

  TimeNs now() const override;
  TimeNs costNow() const override;
  bool waitFrame(CameraFrame& frame, TimeNs deadline) override;
  bool waitFrame(JointSensorFrame& frame, TimeNs deadline) override;
  void write(const JointTargets& targets) override;
  void write(const LedState& state) override;

  // Reads frames until a Sensors frame has been taken in. Caller holds no lock.
  bool receiveStep(int timeoutMs);
  bool sendActuators(std::uint32_t sequence);
  void fail(std::string message);
  void end(std::string message);  // the daemon ended the session properly
  void readerLoop();

  BackendOptions options_;
  bridge::Link link_;
  bool lockstep_ = true;
  NetworkSettings networkSettings_;
  std::unique_ptr<UdpNetwork> network_;
  TimeNs epochCost_ = 0;
  std::atomic<TimeNs> now_{0};

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::mutex sendMutex_;
  JointTargets targets_{};
  LedState leds_{};
  JointSensorFrame sensors_{};
  std::uint64_t sensorsReadSequence_ = 0;
  std::uint32_t lastStep_ = 0;
  bool haveStep_ = false;
  // Three buffers: the one the reader of camera() holds, the latest, and the one being filled.
  std::array<std::vector<std::uint8_t>, 3> frameBuffers_;
  int latestBuffer_ = 0;
  int heldBuffer_ = -1;
  int fillBuffer_ = 1;
  bool pendingFrame_ = false;  // a Camera frame is in fillBuffer_, waiting for its Sensors
  CameraFrame pending_{};
  CameraFrame latestFrame_{};
  std::uint64_t frameReadSequence_ = 0;
  bool stopping_ = false;
  bool failed_ = false;
  std::atomic<bool> alive_{true};
  std::string failure_;
  std::thread reader_;
  HeldImu imu_;
  HeldDistanceSensors psd_;
  HeldButtons buttons_;
  AudioQueue microphones_;
};

}  // namespace trot::hal
