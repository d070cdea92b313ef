#include "match_stepper.hpp"

#include <time.h>

#include <algorithm>
#include <numeric>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace trot::tools {
namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

double threadCpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

std::size_t poolSize(int threads, std::size_t robots) {
  return std::clamp<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), 1, std::max<std::size_t>(robots, 1));
}

// Between two steps a worker waits for the caller's serial part (the world, the referee: some
// ten microseconds) and on a frame step for the other threads' last robot: spinning that long
// costs less than a sleep and a wake-up, longer waits sleep.
constexpr auto kSpin = std::chrono::microseconds(60);

void relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

// Spins until `done()` or kSpin has passed; true when done.
template <class Done>
bool spinUntil(Done done) {
  const auto until = Clock::now() + kSpin;
  for (;;) {
    for (int i = 0; i < 64; ++i) {
      if (done()) return true;
      relax();
    }
    if (Clock::now() >= until) return done();
  }
}

}  // namespace

RobotStepper::RobotStepper(std::vector<Robot> robots, int threads)
    : robots_(std::move(robots)), times_(robots_.size()), order_(robots_.size()) {
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  const std::size_t n = poolSize(threads, robots_.size());
  workers_.reserve(n - 1);
  for (std::size_t i = 1; i < n; ++i)
    workers_.emplace_back([this, i] {
      std::uint64_t seen = 0;
      while (waitForStart(seen)) {
        work(i);
        if (busy_.fetch_sub(1) == 1 && callerSleeping_.load()) busy_.notify_all();
      }
    });
}

RobotStepper::~RobotStepper() {
  if (workers_.empty()) return;
  stop_ = true;
  generation_.fetch_add(1);
  generation_.notify_all();
  for (auto& t : workers_) t.join();
}

bool RobotStepper::waitForStart(std::uint64_t& seen) {
  const auto started = [&] { return generation_.load(std::memory_order_acquire) != seen; };
  if (!spinUntil(started)) {
    // Said before looking again, and looked at after saying: either the caller sees a sleeper
    // and wakes it, or this thread sees the new step (both sequentially consistent).
    sleeping_.fetch_add(1);
    while (generation_.load() == seen) generation_.wait(seen);
    sleeping_.fetch_sub(1);
  }
  seen = generation_.load(std::memory_order_acquire);
  return !stop_;
}

void RobotStepper::waitForDone() {
  const auto done = [&] { return busy_.load(std::memory_order_acquire) == 0; };
  if (spinUntil(done)) return;
  callerSleeping_.store(true);
  for (int busy = busy_.load(); busy != 0; busy = busy_.load()) busy_.wait(busy);
  callerSleeping_.store(false);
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
  t.wallS[Sim] += seconds(t0, t1);
  t.wallS[Motion] += seconds(t1, t2);
  t.wallS[Cognition] += seconds(t2, t3);
  if (frame_) t.lastFrameS = seconds(t0, t3);
}

// The same, with the thread's CPU clock read between the parts.
void RobotStepper::runSampled(std::size_t i) {
  const Robot& r = robots_[i];
  Times& t = times_[i];
  const double c0 = threadCpuNow();
  const auto t0 = Clock::now();
  r.backend->advance();
  const double c1 = threadCpuNow();
  const auto t1 = Clock::now();
  r.runtime->motionCycle();
  const double c2 = threadCpuNow();
  const auto t2 = Clock::now();
  r.runtime->cognitionCycle();
  const double c3 = threadCpuNow();
  const auto t3 = Clock::now();
  const std::array<double, kParts> wall{seconds(t0, t1), seconds(t1, t2), seconds(t2, t3)};
  const std::array<double, kParts> cpu{c1 - c0, c2 - c1, c3 - c2};
  for (std::size_t p = 0; p < kParts; ++p) {
    t.wallS[p] += wall[p];
    t.sampledWallS[p] += wall[p];
    t.sampledCpuS[p] += cpu[p];
  }
  t.lastFrameS = seconds(t0, t3);
}

void RobotStepper::work(std::size_t thread) {
  if (!frame_ && thread != kAlone) {
    // Between frames each thread keeps the same share of the robots, so that a robot's state
    // stays in one core's cache over the seven short steps.
    const std::size_t threads = workers_.size() + 1, n = robots_.size();
    for (std::size_t r = thread * n / threads; r < (thread + 1) * n / threads; ++r) run(r);
    return;
  }
  // Robots taken one at a time in turn, so a thread that got cheap robots takes more.
  for (;;) {
    const std::size_t k = next_.fetch_add(1, std::memory_order_relaxed);
    if (k >= order_.size()) return;
    if (sampled_)
      runSampled(order_[k]);
    else
      run(order_[k]);
  }
}

// Dearest first (ties by robot), so that the last robots taken are the cheap ones.
void RobotStepper::order() {
  std::sort(order_.begin(), order_.end(), [this](std::size_t a, std::size_t b) {
    return times_[a].lastFrameS != times_[b].lastFrameS ? times_[a].lastFrameS > times_[b].lastFrameS : a < b;
  });
}

void BetweenFrames::frameStep(Clock::time_point now) {
  if (frames_ >= 0 && frames_ < kEpochFrames) {
    ++frames_;
    return;
  }
  const double elapsed = std::chrono::duration<double>(now - epochStart_).count();
  switch (phase_) {
    case Phase::Warmup:  // the first epoch (loading, the first frames) is no measure
      if (frames_ >= 0) phase_ = Phase::ProbeShared;
      break;
    case Phase::ProbeShared:
      sharedS_ = elapsed;
      phase_ = Phase::ProbeSerial;
      break;
    case Phase::ProbeSerial:
      holdShared_ = sharedS_ <= elapsed;
      ++probes_;
      sharedWins_ += holdShared_ ? 1 : 0;
      phase_ = Phase::Hold;
      held_ = 0;
      break;
    case Phase::Hold:
      if (++held_ == kHoldEpochs) phase_ = Phase::ProbeShared;
      break;
  }
  epochStart_ = now;
  frames_ = 1;
}

void RobotStepper::step(bool frame) {
  const auto begin = Clock::now();
  frame_ = frame;
  sampled_ = frame && frameSteps_ % kCpuSample == 0;
  if (frame) {
    order();
    ++frameSteps_;
    if (!workers_.empty()) betweenFrames_.frameStep(begin);
  } else {
    ++between_;
  }
  const bool alone = workers_.empty() || (!frame && !betweenFrames_.shared());
  if (!frame && !alone) ++sharedBetween_;
  if (alone) {
    next_.store(0, std::memory_order_relaxed);
    work(kAlone);
  } else {
    next_.store(0, std::memory_order_relaxed);
    busy_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
    generation_.fetch_add(1);  // publishes frame_, sampled_, order_, next_ and busy_
    if (sleeping_.load() > 0) generation_.notify_all();
    work(0);
    waitForDone();  // and orders everything the workers did before the code after it
  }
  const double wall = seconds(begin, Clock::now());
  wallS_ += wall;
  if (frame) frameWallS_ += wall;
}

}  // namespace trot::tools
