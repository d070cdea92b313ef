#pragma once
// Replaces global operator new for one test binary so a test can count heap allocations over a
// stretch of code. Include this header in exactly ONE translation unit of a test executable
// (the replacement functions are ordinary, non-inline definitions). The replacement only counts;
// it allocates with malloc as usual.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"  // malloc pairs with free by design
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace trot::testing {
inline std::atomic<std::uint64_t> gAllocations{0};
inline std::atomic<bool> gCounting{false};

// Counts allocations made while it is alive.
class AllocationCounter {
 public:
  AllocationCounter() {
    gAllocations = 0;
    gCounting = true;
  }
  ~AllocationCounter() { gCounting = false; }
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  std::uint64_t count() const { return gAllocations.load(); }
};
}  // namespace trot::testing

void* operator new(std::size_t size) {
  if (trot::testing::gCounting.load(std::memory_order_relaxed))
    trot::testing::gAllocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, std::align_val_t align) {
  if (trot::testing::gCounting.load(std::memory_order_relaxed))
    trot::testing::gAllocations.fetch_add(1, std::memory_order_relaxed);
  const auto alignment = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(alignment, (size + alignment - 1) & ~(alignment - 1))) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
