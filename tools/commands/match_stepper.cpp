#include "match_stepper.hpp"

#include <algorithm>

namespace trot::tools {
namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
std::ptrdiff_t poolSize(int threads, std::size_t robots) {
  return static_cast<std::ptrdiff_t>(
      std::clamp<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), 1, std::max<std::size_t>(robots, 1)));
}
}  // namespace

RobotStepper::RobotStepper(std::vector<Robot> robots, int threads)
    : robots_(std::move(robots)),
      times_(robots_.size()),
      start_(poolSize(threads, robots_.size())),
      done_(poolSize(threads, robots_.size())) {
  const std::ptrdiff_t n = poolSize(threads, robots_.size());
  workers_.reserve(static_cast<std::size_t>(n - 1));
  for (std::ptrdiff_t i = 1; i < n; ++i)
    workers_.emplace_back([this] {
      for (;;) {
        start_.arrive_and_wait();
        if (stop_.load(std::memory_order_acquire)) return;
        work();
        done_.arrive_and_wait();
      }
    });
}

RobotStepper::~RobotStepper() {
  if (workers_.empty()) return;
  stop_.store(true, std::memory_order_release);
  start_.arrive_and_wait();
  for (auto& t : workers_) t.join();
}

void RobotStepper::run(std::size_t i) {
  const Robot& r = robots_[i];
  Times& t = times_[i];
  const auto t0 = Clock::now();
  r.backend->advance();
  const auto t1 = Clock::now();
  r.runtime->motionCycle();
  const auto t2 = Clock::now();
  r.runtime->cognitionCycle();
  const auto t3 = Clock::now();
  t.simS += seconds(t0, t1);
  t.motionS += seconds(t1, t2);
  t.cognitionS += seconds(t2, t3);
}

void RobotStepper::work() {
  // Robots taken one at a time in turn, so a thread that got cheap robots takes more.
  for (;;) {
    const std::size_t i = next_.fetch_add(1, std::memory_order_relaxed);
    if (i >= robots_.size()) return;
    run(i);
  }
}

void RobotStepper::step(bool parallel) {
  const auto begin = Clock::now();
  if (!parallel || workers_.empty()) {
    for (std::size_t i = 0; i < robots_.size(); ++i) run(i);
  } else {
    next_.store(0, std::memory_order_relaxed);
    start_.arrive_and_wait();  // the barrier orders next_ and everything before it for the workers
    work();
    done_.arrive_and_wait();  // and everything the workers did before the code after it
  }
  wallS_ += seconds(begin, Clock::now());
}

}  // namespace trot::tools
