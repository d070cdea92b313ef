// Proves the real-time rule: after start-up, neither loop touches the heap. Global operator new
// is replaced to count every allocation in the process; 1,000 cognition cycles (8,000 motion
// cycles) of the simulated robot, with the cycle log on, must count zero.
// The replaced operators pair malloc with free by design.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>

#include "trot/firmware/config_schema.hpp"
#include "trot/firmware/runtime.hpp"
#include "trot/hal/backends.hpp"
#include "trot/sim/register.hpp"

namespace {
std::atomic<std::uint64_t> gAllocations{0};
std::atomic<bool> gCounting{false};
}  // namespace

void* operator new(std::size_t size) {
  if (gCounting.load(std::memory_order_relaxed)) gAllocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, std::align_val_t align) {
  if (gCounting.load(std::memory_order_relaxed)) gAllocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::aligned_alloc(static_cast<std::size_t>(align), (size + static_cast<std::size_t>(align) - 1) &
                                                                        ~(static_cast<std::size_t>(align) - 1)))
    return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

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
  gAllocations = 0;
  gCounting = true;
  runtime.runLockstep(1010);
  gCounting = false;
  EXPECT_EQ(runtime.cognitionCycles(), 1010U);
  EXPECT_GE(runtime.motionCycles() - motionBefore, 8000U);
  EXPECT_EQ(gAllocations.load(), 0U) << "heap allocations inside the loops with backend " << backendKind;
}
}  // namespace

TEST(Allocations, NoneInLoopsWithSimBackend) { expectNoAllocations("sim"); }
TEST(Allocations, NoneInLoopsWithNullBackend) { expectNoAllocations("null"); }

int main(int argc, char** argv) {
  trot::sim::registerBackends();
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
