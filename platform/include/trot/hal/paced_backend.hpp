#pragma once
// Shared pacing for backends that produce their own frames (null, sim): in lockstep the caller
// advances time one motion step at a time; in real time a thread does it on the monotonic clock.
// Frames are double-buffered so a reader keeps a stable frame until its next read.
#include <array>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "trot/hal/hal.hpp"

namespace trot::hal {

class PacedBackend : public Backend,
                     protected Clock,
                     protected Camera,
                     protected JointSensors,
                     protected JointActuators {
 public:
  explicit PacedBackend(const BackendOptions& options);
  ~PacedBackend() override;
  PacedBackend(const PacedBackend&) = delete;
  PacedBackend& operator=(const PacedBackend&) = delete;

  Clock& clock() override { return *this; }
  Camera& camera() override { return *this; }
  JointSensors& jointSensors() override { return *this; }
  JointActuators& jointActuators() override { return *this; }

  bool ownsTime() const override { return lockstep_; }
  bool advance() override;
  void start() override;
  void stop() override;

 protected:
  // Called with the lock held, once per motion step, after time has moved to `now`.
  virtual void simulateStep(TimeNs now, const JointTargets& targets, JointSensorFrame& sensors) = 0;
  // Called with the lock held when a camera frame is due; fills width*height*2 bytes.
  virtual void renderFrame(TimeNs now, std::uint8_t* yuyv, std::uint16_t& width, std::uint16_t& height) = 0;

  TimeNs now() const override;
  TimeNs costNow() const override;
  bool waitFrame(CameraFrame& frame, TimeNs deadline) override;
  bool waitFrame(JointSensorFrame& frame, TimeNs deadline) override;
  void write(const JointTargets& targets) override;

  const BackendOptions& options() const { return options_; }
  std::mutex& mutex() { return mutex_; }

 private:
  void stepLocked();

  BackendOptions options_;
  bool lockstep_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::atomic<TimeNs> now_{0};
  std::atomic<TimeNs> epochCost_{0};  // real time: where now() counts from (set again at start())
  std::uint64_t steps_ = 0;
  std::uint64_t stepsPerFrame_ = 8;
  JointTargets targets_{};
  JointSensorFrame sensors_{};
  std::uint64_t sensorsReadSequence_ = 0;
  std::array<std::vector<std::uint8_t>, 2> frameBuffers_;
  int frontBuffer_ = 0;
  CameraFrame latestFrame_{};
  std::uint64_t frameReadSequence_ = 0;
  bool stopping_ = false;
  std::thread pacer_;
};

}  // namespace trot::hal
