// Proves the real-time rule: after start-up, neither loop touches the heap. Global operator new
// is replaced to count every allocation in the process; 1,000 cognition cycles (8,000 motion
// cycles) of the simulated robot, with the cycle log on, must count zero.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "counting_new.hpp"
#include "trot/firmware/config_schema.hpp"
#include "trot/firmware/runtime.hpp"
#include "trot/firmware/view_probe.hpp"
#include "trot/hal/backends.hpp"
#include "trot/sim/register.hpp"

namespace {
// With `view`, a live view's probe is attached, its camera asked for, and a reader thread takes
// its snapshots as fast as it can all along (the reader itself only copies: it does not allocate).
void expectNoAllocations(const std::string& backendKind, bool view = false) {
  const auto schema = trot::firmware::makeConfigSchema();
  trot::Config config(schema);
  trot::hal::BackendOptions backendOptions;
  backendOptions.kind = backendKind;
  backendOptions.lockstep = true;
  std::string error;
  auto backend = trot::hal::makeBackend(backendOptions, error);
  ASSERT_TRUE(backend) << error;
  trot::firmware::RuntimeOptions options;
  options.logPath = (std::filesystem::temp_directory_path() / ("trot_alloc_" + backendKind + ".log")).string();
  options.configDump = config.dump();
  trot::firmware::Runtime runtime(config, *backend, options);
  trot::firmware::ViewProbe probe(10001);
  std::atomic<bool> reading{view};
  std::atomic<std::uint64_t> snapshots{0};
  std::thread reader;
  if (view) {
    runtime.attachView(&probe);
    probe.wantCamera(true);
    reader = std::thread([&] {
      while (reading) {
        if (probe.latest().valid && probe.latestCamera().width > 0) snapshots.fetch_add(1, std::memory_order_relaxed);
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    });
  }
  runtime.runLockstep(10);  // warm-up: first cycles may size internal buffers
  const std::uint64_t motionBefore = runtime.motionCycles();
  std::uint64_t allocations = 0;
  {
    const trot::testing::AllocationCounter counter;
    runtime.runLockstep(1010);
    allocations = counter.count();
  }
  reading = false;
  if (reader.joinable()) reader.join();
  runtime.attachView(nullptr);
  if (view) {
    EXPECT_GT(snapshots.load(), 0U) << "the reader never saw a snapshot with a camera frame";
    EXPECT_EQ(probe.latest().cycle + 1, runtime.cognitionCycles()) << "the probe's last snapshot is not the last cycle";
  }
  EXPECT_EQ(runtime.cognitionCycles(), 1010U);
  EXPECT_GE(runtime.motionCycles() - motionBefore, 8000U);
  EXPECT_EQ(allocations, 0U) << "heap allocations inside the loops with backend " << backendKind;
}
}  // namespace

TEST(Allocations, NoneInLoopsWithSimBackend) { expectNoAllocations("sim"); }
TEST(Allocations, NoneInLoopsWithNullBackend) { expectNoAllocations("null"); }
TEST(Allocations, NoneInLoopsWithALiveViewReading) { expectNoAllocations("sim", true); }

int main(int argc, char** argv) {
  trot::sim::registerBackends();
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
