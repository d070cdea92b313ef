#pragma once
// The per-robot phase of a lockstep match step: every in-process robot advances its sim backend
// (servos in; sensors and, when due, a rendered camera frame out), runs its motion cycle and its
// cognition cycle. Robots touch only their own backend and runtime and queue what they send in
// their own outbox of the match network, so the phase runs on a small fixed pool of threads;
// everything shared (routing the outboxes, the world, the referee) stays serial after it.
//
//   RobotStepper stepper(robots, threads);   // threads - 1 workers; the caller is the first
//   while (...) {
//     stepper.step(frame);   // all robots, one motion step each
//     network.pump(t); world.step(dt); referee.step(dt);
//   }
//
// Frame steps run on the pool, the robots dearest first (by their cost on the last frame), so
// that no thread is left with a dear robot at the end. The short steps between frames (a few
// microseconds per robot) run on the pool too when that is faster: on an idle machine the
// workers, spinning a little while before they sleep, take them at no wake-up cost; on a busy
// one a step would wait for whichever thread lost its core, and the caller alone is faster. The
// stepper times both ways now and then (BetweenFrames) and keeps the faster. Which thread runs a
// robot changes nothing a robot computes, so a match gives the same result with any thread count.
// Nothing allocates after construction.
#include <array>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

#include "trot/firmware/runtime.hpp"
#include "trot/hal/hal.hpp"

namespace trot::tools {

// Whether the steps between frames are shared by the pool: an epoch of kEpochFrames frames
// shared, one on the caller alone, then the faster for kHoldEpochs epochs, and again.
class BetweenFrames {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr int kEpochFrames = 32;
  static constexpr int kHoldEpochs = 12;
  // At the start of every frame step.
  void frameStep(Clock::time_point now);
  bool shared() const {
    return phase_ == Phase::Warmup || phase_ == Phase::ProbeShared || (phase_ == Phase::Hold && holdShared_);
  }
  int probes() const { return probes_; }
  int sharedWins() const { return sharedWins_; }

 private:
  enum class Phase : std::uint8_t { Warmup, ProbeShared, ProbeSerial, Hold } phase_ = Phase::Warmup;
  Clock::time_point epochStart_{};
  int frames_ = -1;
  int held_ = 0;
  double sharedS_ = 0.0;
  bool holdShared_ = true;
  int probes_ = 0;
  int sharedWins_ = 0;
};

class RobotStepper {
 public:
  struct Robot {
    hal::Backend* backend = nullptr;
    firmware::Runtime* runtime = nullptr;
  };
  // Wall seconds one robot spent in each part of its steps (sums over robots may exceed wall),
  // and on every kCpuSample-th frame step the wall and the thread CPU time of the same parts:
  // CPU time is what a part computed, wall minus CPU the time its thread waited for a core.
  enum Part : std::size_t { Sim, Motion, Cognition, kParts };  // Sim: backend advance and render
  struct alignas(64) Times {
    std::array<double, kParts> wallS{};
    std::array<double, kParts> sampledWallS{};
    std::array<double, kParts> sampledCpuS{};
    double lastFrameS = 0.0;  // the robot's wall time on the last frame step, to order the next
  };
  static constexpr std::uint64_t kCpuSample = 8;  // the thread CPU clock is a system call

  RobotStepper(std::vector<Robot> robots, int threads);
  ~RobotStepper();
  RobotStepper(const RobotStepper&) = delete;
  RobotStepper& operator=(const RobotStepper&) = delete;

  // One motion step of every robot; `frame`: the step that renders and runs cognition.
  void step(bool frame);

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  const std::vector<Times>& times() const { return times_; }
  double wallS() const { return wallS_; }            // wall-clock seconds inside step()
  double frameWallS() const { return frameWallS_; }  // of which on frame steps
  std::uint64_t frameSteps() const { return frameSteps_; }
  std::uint64_t sharedBetweenSteps() const { return sharedBetween_; }  // steps between frames on the pool
  std::uint64_t betweenSteps() const { return between_; }
  const BetweenFrames& betweenFrames() const { return betweenFrames_; }
  std::uint64_t sampledSteps() const { return (frameSteps_ + kCpuSample - 1) / kCpuSample; }

 private:
  // The robots `thread` runs in this step (kAlone: the caller runs them all).
  void work(std::size_t thread);
  static constexpr std::size_t kAlone = ~std::size_t{0};
  void run(std::size_t robot);
  void runSampled(std::size_t robot);
  void order();
  bool waitForStart(std::uint64_t& seen);  // false: stop
  void waitForDone();

  std::vector<Robot> robots_;
  std::vector<Times> times_;
  std::vector<std::size_t> order_;  // the robots of the next frame step, dearest first
  std::vector<std::thread> workers_;
  // A step: the caller sets frame_, sampled_ and next_, then bumps generation_ (which publishes
  // them); each worker takes robots, then counts busy_ down. Who waits spins for up to kSpin,
  // then sleeps on the atomic; the other side wakes it only when it says it sleeps.
  bool frame_ = false;
  bool sampled_ = false;
  bool stop_ = false;
  alignas(64) std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> sleeping_{0};  // workers asleep on generation_
  alignas(64) std::atomic<std::size_t> next_{0};
  alignas(64) std::atomic<int> busy_{0};  // workers still in the current step
  std::atomic<bool> callerSleeping_{false};
  double wallS_ = 0.0;
  double frameWallS_ = 0.0;
  std::uint64_t frameSteps_ = 0;
  std::uint64_t between_ = 0;
  std::uint64_t sharedBetween_ = 0;
  BetweenFrames betweenFrames_;
};

}  // namespace trot::tools
