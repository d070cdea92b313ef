#pragma once
// The Lua heap (ArduPilot's AP_Scripting discipline: the scripts get a heap of their own, set
// aside at start-up). A lua_Alloc that
//   - refuses to grow past a limit, so a runaway script gets a Lua memory error instead of
//     taking the robot's memory;
//   - hands out blocks from one region reserved when the engine is built, never from malloc,
//     so a tick allocates nothing from the process heap (and, in a match, robots stepped on
//     different threads do not meet on malloc's locks).
// Blocks come in size classes (16-byte steps up to 512 bytes, then four classes per power of
// two); a freed block waits on its class's free list for the next block of that class, and the
// untouched rest of the region serves a class whose list is empty. The region is twice the
// limit, so that blocks parked on other classes' lists leave room for the limit; pages of it are
// touched only when first used. Lua passes every block's size when it frees or resizes it, so
// blocks carry no header.
//
// Below the limit lies a soft limit (the limit less a reserve of a sixteenth, at least 64 KiB
// where the limit allows): the engine's hook turns crossing it into an error that names the
// script line, while the reserve still serves the message handler's traceback. Only a burst of
// allocations between two hook calls reaches the hard limit, where Lua raises its bare memory
// error.
#include <array>
#include <cstddef>
#include <memory>

namespace trot::behaviors {

class CappedAllocator {
 public:
  explicit CappedAllocator(std::size_t limitBytes);
  CappedAllocator(const CappedAllocator&) = delete;
  CappedAllocator& operator=(const CappedAllocator&) = delete;
  // Forgets every block (the Lua state using them must be closed): the region is kept, with its
  // pages, for the next state, so a reload takes nothing from malloc and faults in nothing.
  void reset();
  // Matches lua_Alloc; `ud` is the CappedAllocator.
  static void* allocate(void* ud, void* ptr, std::size_t oldSize, std::size_t newSize);

  std::size_t used() const { return used_; }  // bytes Lua holds (as it asked for them)
  std::size_t peak() const { return peak_; }
  std::size_t limit() const { return limit_; }
  std::size_t softLimit() const { return softLimit_; }
  bool overSoftLimit() const { return used_ > softLimit_; }
  std::size_t refusals() const { return refusals_; }
  // Bytes handed out so far, freed or not: what drives the collector's work.
  std::size_t allocated() const { return allocated_; }
  // How much of the region has been carved into blocks (the most it has ever held at once).
  std::size_t regionTouched() const { return carved_; }
  std::size_t regionBytes() const { return regionBytes_; }

  // The block size a request is served with, and its class; exposed for the tests.
  static std::size_t classSize(std::size_t bytes);

 private:
  static constexpr int kSmallClasses = 32;  // 16 .. 512 bytes
  static constexpr int kClasses = kSmallClasses + 4 * 56;
  static int classOf(std::size_t bytes);
  static std::size_t sizeOfClass(int c);
  void* take(std::size_t bytes);
  void give(void* block, std::size_t bytes);

  std::size_t limit_;
  std::size_t softLimit_;
  std::size_t regionBytes_;
  std::unique_ptr<std::byte[]> region_;
  std::size_t carved_ = 0;
  std::array<void*, kClasses> freeList_{};
  std::size_t used_ = 0;
  std::size_t peak_ = 0;
  std::size_t refusals_ = 0;
  std::size_t allocated_ = 0;
};

}  // namespace trot::behaviors
