#pragma once
// The Lua heap cap (ArduPilot's AP_Scripting discipline): lua_Alloc that refuses to grow past a
// limit, so a runaway script gets a Lua memory error instead of taking the robot's memory.
#include <cstddef>

namespace trot::behaviors {

class CappedAllocator {
 public:
  explicit CappedAllocator(std::size_t limitBytes) : limit_(limitBytes) {}
  // Matches lua_Alloc; `ud` is the CappedAllocator.
  static void* allocate(void* ud, void* ptr, std::size_t oldSize, std::size_t newSize);

  std::size_t used() const { return used_; }
  std::size_t peak() const { return peak_; }
  std::size_t limit() const { return limit_; }
  std::size_t refusals() const { return refusals_; }
  // Bytes handed out so far, freed or not: what drives the collector's work.
  std::size_t allocated() const { return allocated_; }

 private:
  std::size_t limit_;
  std::size_t used_ = 0;
  std::size_t peak_ = 0;
  std::size_t refusals_ = 0;
  std::size_t allocated_ = 0;
};

}  // namespace trot::behaviors
