#pragma once
// The view's controls over a lockstep run: pause, step one cognition frame, and the speed (1x,
// 4x, or as fast as possible). The stepping thread asks once per cognition frame; without a
// pause and at full speed that costs two atomic loads and no lock.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <nlohmann/json.hpp>

namespace trot::view {

class ViewControls {
 public:
  // `speed`: the factor over real time to start with; 0 is as fast as possible.
  explicit ViewControls(double speed);

  void pause();
  void resume();
  // Runs this many cognition frames, then pauses again.
  void step(int frames);
  void setSpeed(double speed);
  nlohmann::json json() const;
  bool paused() const { return paused_.load(std::memory_order_relaxed); }
  double speed() const { return speed_.load(std::memory_order_relaxed); }
  // The steps asked for and not yet taken, now taken (a replay moves on by them).
  int takeSteps();
  // The command of a control request (pause, resume, step, speed); false when unknown.
  bool apply(const std::string& command, const std::string& value);

  // The stepping thread, after each cognition frame at `simTime` (s): waits while paused, then
  // keeps the run from getting ahead of the wall clock times the speed.
  void frameDone(double simTime);
  // Wakes a waiting frameDone for good (the run is ending).
  void release();

 private:
  using Clock = std::chrono::steady_clock;
  void reanchor(double simTime);

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::atomic<bool> paused_{false};
  std::atomic<double> speed_;
  std::atomic<bool> released_{false};
  int steps_ = 0;
  bool anchored_ = false;
  Clock::time_point anchorWall_;
  double anchorSim_ = 0.0;
};

}  // namespace trot::view
