#include "trot/hal/paced_backend.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>

#include "frame_wait.hpp"
#include "trot/hal/monotonic_clock.hpp"

namespace trot::hal {
namespace {}  // namespace

PacedBackend::PacedBackend(const BackendOptions& options)
    : options_(options), lockstep_(options.lockstep), epochCost_(monotonicNs()) {
  const TimeNs motion = options.motionPeriod > 0 ? options.motionPeriod : 5 * kNsPerMs;
  stepsPerFrame_ = static_cast<std::uint64_t>(std::max<TimeNs>(1, options.cameraPeriod / motion));
  for (auto& buffer : frameBuffers_) buffer.assign(kMaxCameraBytes, 0);
}

PacedBackend::~PacedBackend() { stop(); }

TimeNs PacedBackend::now() const {
  if (lockstep_) return now_.load(std::memory_order_acquire);
  return monotonicNs() - epochCost_.load(std::memory_order_relaxed);
}

TimeNs PacedBackend::costNow() const { return monotonicNs(); }

void PacedBackend::stepLocked() {
  const TimeNs motion = options_.motionPeriod;
  const TimeNs t = static_cast<TimeNs>(steps_ + 1) * motion;
  if (lockstep_) now_.store(t, std::memory_order_release);
  ++steps_;
  simulateStep(t, targets_, sensors_);
  sensors_.timestamp = t;
  sensors_.sequence = steps_;
  if (steps_ % stepsPerFrame_ == 0) {
    const int back = 1 - frontBuffer_;
    std::uint16_t w = 0;
    std::uint16_t h = 0;
    renderFrame(t, frameBuffers_[static_cast<std::size_t>(back)].data(), w, h);
    frontBuffer_ = back;
    latestFrame_.yuyv = frameBuffers_[static_cast<std::size_t>(back)].data();
    latestFrame_.width = w;
    latestFrame_.height = h;
    latestFrame_.timestamp = t;
    latestFrame_.sequence = steps_ / stepsPerFrame_;
  }
}

bool PacedBackend::advance() {
  if (!lockstep_) return false;
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return false;
    stepLocked();
  }
  changed_.notify_all();
  return true;
}

void PacedBackend::start() {
  if (lockstep_ || pacer_.joinable()) return;
  // Real time starts now: frame timestamps count motion steps from here, so now() must count
  // from here too, or every frame would look late by the time the runtime took to start.
  const TimeNs epoch = monotonicNs() - static_cast<TimeNs>(steps_) * options_.motionPeriod;
  epochCost_ = epoch;
  pacer_ = std::thread([this, epoch] {
    TimeNs next = epoch + static_cast<TimeNs>(steps_) * options_.motionPeriod;
    for (;;) {
      next += options_.motionPeriod;
      const TimeNs wait = next - monotonicNs();
      if (wait > 0) {
        timespec ts{static_cast<time_t>(wait / 1'000'000'000), static_cast<long>(wait % 1'000'000'000)};
        nanosleep(&ts, nullptr);
      }
      {
        std::lock_guard lock(mutex_);
        if (stopping_) return;
        stepLocked();
      }
      changed_.notify_all();
    }
  });
}

void PacedBackend::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (pacer_.joinable()) pacer_.join();
}

bool PacedBackend::waitFrame(CameraFrame& frame, TimeNs deadline) {
  std::unique_lock lock(mutex_);
  return waitForFrame(
      lock, changed_, lockstep_, deadline, [&] { return takeIfNewer(latestFrame_, frameReadSequence_, frame); },
      [&] { return stopping_; }, [&] { return now(); });
}

bool PacedBackend::waitFrame(JointSensorFrame& frame, TimeNs deadline) {
  std::unique_lock lock(mutex_);
  return waitForFrame(
      lock, changed_, lockstep_, deadline, [&] { return takeIfNewer(sensors_, sensorsReadSequence_, frame); },
      [&] { return stopping_; }, [&] { return now(); });
}

void PacedBackend::write(const JointTargets& targets) {
  std::lock_guard lock(mutex_);
  targets_ = targets;
}

}  // namespace trot::hal
