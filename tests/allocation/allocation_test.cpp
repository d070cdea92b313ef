// Proves the real-time rule: after start-up, neither loop touches the heap. Global operator new
// is replaced to count every allocation in the process; 1,000 cognition cycles (8,000 motion
// cycles) of the simulated robot, with the cycle log on, must count zero.
#include <gtest/gtest.h>

#include <filesystem>

#include "counting_new.hpp"
#include "trot/firmware/config_schema.hpp"
#include "trot/firmware/runtime.hpp"
#include "trot/hal/backends.hpp"
#include "trot/sim/register.hpp"

namespace {
void expectNoAllocations(const std::string& backendKind) {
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
  runtime.runLockstep(10);  // warm-up: first cycles may size internal buffers
  const std::uint64_t motionBefore = runtime.motionCycles();
  std::uint64_t allocations = 0;
  {
    const trot::testing::AllocationCounter counter;
    runtime.runLockstep(1010);
    allocations = counter.count();
  }
  EXPECT_EQ(runtime.cognitionCycles(), 1010U);
  EXPECT_GE(runtime.motionCycles() - motionBefore, 8000U);
  EXPECT_EQ(allocations, 0U) << "heap allocations inside the loops with backend " << backendKind;
}
}  // namespace

TEST(Allocations, NoneInLoopsWithSimBackend) { expectNoAllocations("sim"); }
TEST(Allocations, NoneInLoopsWithNullBackend) { expectNoAllocations("null"); }

int main(int argc, char** argv) {
  trot::sim::registerBackends();
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
