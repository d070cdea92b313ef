#include "trot/view/controls.hpp"

#include <algorithm>
#include <string>
#include <thread>
#include <utility>

namespace trot::view {

ViewControls::ViewControls(double speed) : speed_(speed) {}

void ViewControls::pause() {
  const std::lock_guard lock(mutex_);
  paused_ = true;
  steps_ = 0;
}

void ViewControls::resume() {
  const std::lock_guard lock(mutex_);
  paused_ = false;
  anchored_ = false;
  changed_.notify_all();
}

void ViewControls::step(int frames) {
  const std::lock_guard lock(mutex_);
  paused_ = true;
  steps_ += std::max(1, frames);
  changed_.notify_all();
}

void ViewControls::setSpeed(double speed) {
  const std::lock_guard lock(mutex_);
  speed_ = std::max(0.0, speed);
  anchored_ = false;
}

nlohmann::json ViewControls::json() const {
  const std::lock_guard lock(mutex_);
  return {{"paused", paused_.load()}, {"speed", speed_.load()}, {"steps_pending", steps_}};
}

int ViewControls::takeSteps() {
  const std::lock_guard lock(mutex_);
  return std::exchange(steps_, 0);
}

bool ViewControls::apply(const std::string& command, const std::string& value) {
  try {
    if (command == "pause") {
      pause();
    } else if (command == "resume") {
      resume();
    } else if (command == "step") {
      step(value.empty() ? 1 : std::stoi(value));
    } else if (command == "speed") {
      setSpeed(value == "max" ? 0.0 : std::stod(value));
    } else {
      return false;
    }
  } catch (const std::exception&) {
    return false;  // a number that is none
  }
  return true;
}

void ViewControls::release() {
  released_ = true;
  const std::lock_guard lock(mutex_);
  paused_ = false;
  changed_.notify_all();
}

void ViewControls::reanchor(double simTime) {
  anchorWall_ = Clock::now();
  anchorSim_ = simTime;
  anchored_ = true;
}

void ViewControls::frameDone(double simTime) {
  if (!paused_.load(std::memory_order_relaxed) && speed_.load(std::memory_order_relaxed) <= 0.0) return;
  std::unique_lock lock(mutex_);
  if (paused_ && !released_) {
    if (steps_ > 0) {
      --steps_;
    } else {
      changed_.wait(lock, [this] { return !paused_ || steps_ > 0 || released_; });
      if (paused_ && steps_ > 0) --steps_;
    }
    anchored_ = false;
  }
  const double speed = speed_;
  if (speed <= 0.0 || released_) return;
  if (!anchored_) reanchor(simTime);
  const auto due = anchorWall_ + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>((simTime - anchorSim_) / speed));
  lock.unlock();
  std::this_thread::sleep_until(due);
}

}  // namespace trot::view
