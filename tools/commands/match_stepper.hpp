#pragma once
// The per-robot phase of a lockstep match step: every in-process robot advances its sim backend
// (servos in; sensors and, when due, a rendered camera frame out), runs its motion cycle and its
// cognition cycle. Robots touch only their own backend and runtime and queue what they send in
// their own outbox of the match network, so the phase runs on a small fixed pool of threads;
// everything shared (routing the outboxes, the world, the referee) stays serial after it.
//
//   RobotStepper stepper(robots, threads);   // threads - 1 workers; the caller is the first
//   while (...) {
//     stepper.step(parallel);   // all robots, one motion step each
//     network.pump(t); world.step(dt); referee.step(dt);
//   }
//
// Which thread runs a robot changes nothing a robot computes, so a match gives the same result
// with any thread count. Nothing allocates after construction.
#include <atomic>
#include <barrier>
#include <chrono>
#include <cstddef>
#include <thread>
#include <vector>

#include "trot/firmware/runtime.hpp"
#include "trot/hal/hal.hpp"

namespace trot::tools {

class RobotStepper {
 public:
  struct Robot {
    hal::Backend* backend = nullptr;
    firmware::Runtime* runtime = nullptr;
  };
  // Thread-seconds one robot spent in each part of its steps (sum over robots may exceed wall).
  struct alignas(64) Times {
    double simS = 0.0;        // backend advance: sim step and rendering
    double motionS = 0.0;     // firmware motion cycle
    double cognitionS = 0.0;  // firmware cognition cycle
  };

  RobotStepper(std::vector<Robot> robots, int threads);
  ~RobotStepper();
  RobotStepper(const RobotStepper&) = delete;
  RobotStepper& operator=(const RobotStepper&) = delete;

  // One motion step of every robot. On the pool when `parallel` (worth it on the steps that
  // render and run cognition; the others are a few microseconds per robot), else in robot
  // order on the calling thread.
  void step(bool parallel);

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  const std::vector<Times>& times() const { return times_; }
  double wallS() const { return wallS_; }  // wall-clock seconds inside step()

 private:
  void work();
  void run(std::size_t robot);

  std::vector<Robot> robots_;
  std::vector<Times> times_;
  std::barrier<> start_;
  std::barrier<> done_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> stop_{false};
  std::vector<std::thread> workers_;
  double wallS_ = 0.0;
};

}  // namespace trot::tools
