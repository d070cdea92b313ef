// The view's controls over a stepping thread: a pause holds it at the next frame, a step lets one
// frame through, a speed paces frames against the wall clock, release lets go for good.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "trot/view/controls.hpp"

namespace {
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// Frames of 40 ms of simulated time, as fast as the controls let them go.
struct Stepper {
  trot::view::ViewControls& controls;
  std::atomic<int> frames{0};
  std::atomic<bool> stop{false};
  std::thread thread{[this] {
    while (!stop) {
      controls.frameDone(0.04 * (frames + 1));
      ++frames;
    }
  }};
  ~Stepper() {
    stop = true;
    controls.release();
    thread.join();
  }
};

// Waits up to 2 s (a loaded machine) for `frames` to reach `n`.
bool reaches(const std::atomic<int>& frames, int n) {
  const auto end = Clock::now() + 2s;
  while (frames < n && Clock::now() < end) std::this_thread::sleep_for(1ms);
  return frames >= n;
}

TEST(ViewControls, PauseHoldsAndStepLetsOneFrameThrough) {
  trot::view::ViewControls controls(0.0);
  controls.pause();
  Stepper stepper{controls};
  std::this_thread::sleep_for(50ms);
  EXPECT_LE(stepper.frames.load(), 1);  // the frame under way when the pause came
  const int held = stepper.frames;
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(stepper.frames.load(), held);
  controls.step(1);
  EXPECT_TRUE(reaches(stepper.frames, held + 1));
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(stepper.frames.load(), held + 1);
  controls.step(3);
  EXPECT_TRUE(reaches(stepper.frames, held + 4));
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(stepper.frames.load(), held + 4);
  EXPECT_TRUE(controls.json()["paused"].get<bool>());
  controls.resume();
  EXPECT_TRUE(reaches(stepper.frames, held + 100));  // as fast as possible
}

TEST(ViewControls, SpeedPacesFramesAgainstTheWallClock) {
  trot::view::ViewControls controls(4.0);
  Stepper stepper{controls};
  const auto t0 = Clock::now();
  while (stepper.frames < 50) std::this_thread::sleep_for(1ms);
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_GT(wall, 0.45);  // 50 frames of 40 ms at 4x: 0.5 s
  EXPECT_LT(wall, 3.0);   // a loaded machine may be late, never early
}

TEST(ViewControls, ReleaseLetsAPausedRunGo) {
  trot::view::ViewControls controls(0.0);
  controls.pause();
  Stepper stepper{controls};
  std::this_thread::sleep_for(30ms);
  controls.release();
  EXPECT_TRUE(reaches(stepper.frames, 100));
}

TEST(ViewControls, CommandsAndTheirValues) {
  trot::view::ViewControls controls(1.0);
  EXPECT_TRUE(controls.apply("speed", "max"));
  EXPECT_EQ(controls.speed(), 0.0);
  EXPECT_TRUE(controls.apply("speed", "4"));
  EXPECT_EQ(controls.speed(), 4.0);
  EXPECT_FALSE(controls.apply("speed", "fast"));
  EXPECT_FALSE(controls.apply("step", "many"));
  EXPECT_FALSE(controls.apply("jump", ""));
  EXPECT_TRUE(controls.apply("step", "2"));
  EXPECT_TRUE(controls.paused());
  EXPECT_EQ(controls.takeSteps(), 2);
  EXPECT_EQ(controls.takeSteps(), 0);
}

}  // namespace
