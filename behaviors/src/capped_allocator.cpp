#include "trot/behaviors/capped_allocator.hpp"

#include <cstdlib>

namespace trot::behaviors {

void* CappedAllocator::allocate(void* ud, void* ptr, std::size_t oldSize, std::size_t newSize) {
  auto* self = static_cast<CappedAllocator*>(ud);
  // Lua passes the block's type instead of its size when ptr is null.
  const std::size_t previous = ptr != nullptr ? oldSize : 0;
  if (newSize == 0) {
    std::free(ptr);
    self->used_ -= previous;
    return nullptr;
  }
  if (newSize > previous && self->used_ - previous + newSize > self->limit_) {
    ++self->refusals_;
    return nullptr;
  }
  void* block = std::realloc(ptr, newSize);
  if (block == nullptr) return nullptr;
  self->used_ = self->used_ - previous + newSize;
  if (newSize > previous) self->allocated_ += newSize - previous;
  if (self->used_ > self->peak_) self->peak_ = self->used_;
  return block;
}

}  // namespace trot::behaviors
