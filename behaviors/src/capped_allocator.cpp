#include "trot/behaviors/capped_allocator.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>

namespace trot::behaviors {
namespace {
constexpr std::size_t kAlign = 16;  // every class size is a multiple: blocks stay aligned
constexpr std::size_t kSmallMax = 512;
}  // namespace

CappedAllocator::CappedAllocator(std::size_t limitBytes)
    : limit_(limitBytes),
      softLimit_(limitBytes - std::max(limitBytes / 16, std::min<std::size_t>(limitBytes / 4, 64 * 1024))),
      regionBytes_(2 * ((limitBytes + kAlign - 1) / kAlign * kAlign) + kAlign),
      // Not value-initialised: the pages stay untouched (and unbacked) until a block uses them.
      region_(new std::byte[regionBytes_ + kAlign]) {}

void CappedAllocator::reset() {
  carved_ = 0;
  freeList_.fill(nullptr);
  used_ = 0;
  peak_ = 0;
  refusals_ = 0;
  allocated_ = 0;
}

int CappedAllocator::classOf(std::size_t bytes) {
  if (bytes <= kSmallMax) return static_cast<int>((std::max<std::size_t>(bytes, 1) + 15) / 16) - 1;
  // Four classes per power of two: (5, 6, 7, 8) x 2^(p-2) for 2^p < bytes <= 2^(p+1).
  const std::size_t s = bytes - 1;
  const int p = static_cast<int>(std::bit_width(s)) - 1;
  const auto sub = static_cast<int>((s >> (p - 2)) & 3U);
  return kSmallClasses + (p - 9) * 4 + sub;
}

std::size_t CappedAllocator::sizeOfClass(int c) {
  if (c < kSmallClasses) return static_cast<std::size_t>(c + 1) * 16;
  const int p = (c - kSmallClasses) / 4 + 9;
  const int sub = (c - kSmallClasses) % 4;
  return static_cast<std::size_t>(5 + sub) << (p - 2);
}

std::size_t CappedAllocator::classSize(std::size_t bytes) { return sizeOfClass(classOf(bytes)); }

void* CappedAllocator::take(std::size_t bytes) {
  const int c = classOf(bytes);
  if (c >= kClasses) return nullptr;
  void*& head = freeList_[static_cast<std::size_t>(c)];
  if (head != nullptr) {
    void* block = head;
    std::memcpy(&head, block, sizeof(void*));  // the next free block is stored in the block
    return block;
  }
  const std::size_t size = sizeOfClass(c);
  if (size > regionBytes_ - carved_) return nullptr;
  auto base = reinterpret_cast<std::uintptr_t>(region_.get());
  base = (base + kAlign - 1) / kAlign * kAlign;
  void* block = reinterpret_cast<void*>(base + carved_);
  carved_ += size;
  return block;
}

void CappedAllocator::give(void* block, std::size_t bytes) {
  void*& head = freeList_[static_cast<std::size_t>(classOf(bytes))];
  std::memcpy(block, &head, sizeof(void*));
  head = block;
}

void* CappedAllocator::allocate(void* ud, void* ptr, std::size_t oldSize, std::size_t newSize) {
  auto* self = static_cast<CappedAllocator*>(ud);
  // Lua passes the block's type instead of its size when ptr is null.
  const std::size_t previous = ptr != nullptr ? oldSize : 0;
  if (newSize == 0) {
    if (ptr != nullptr) self->give(ptr, previous);
    self->used_ -= previous;
    return nullptr;
  }
  if (newSize > previous && self->used_ - previous + newSize > self->limit_) {
    ++self->refusals_;
    return nullptr;
  }
  void* block = ptr;
  if (ptr == nullptr || classOf(newSize) != classOf(previous)) {
    void* fresh = self->take(newSize);
    if (fresh != nullptr) {
      if (ptr != nullptr) {
        std::memcpy(fresh, ptr, std::min(previous, newSize));
        self->give(ptr, previous);
      }
      block = fresh;
    } else if (ptr == nullptr || newSize > previous) {
      ++self->refusals_;  // Lua keeps the old block when a resize fails
      return nullptr;
    }
    // else a shrink with no smaller block free: it keeps its (larger) block, which must not fail.
  }
  self->used_ = self->used_ - previous + newSize;
  if (newSize > previous) self->allocated_ += newSize - previous;
  self->peak_ = std::max(self->peak_, self->used_);
  return block;
}

}  // namespace trot::behaviors
