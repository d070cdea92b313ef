#pragma once
// A vector with its capacity fixed at compile time: the loops use it where they would otherwise
// allocate. push_back past capacity is refused (returns false), never reallocates.
#include <array>
#include <cstddef>
#include <cstdint>

namespace trot {

template <class T, std::size_t Capacity>
class FixedVector {
 public:
  static constexpr std::size_t kCapacity = Capacity;

  bool push_back(const T& value) {
    if (size_ >= Capacity) return false;
    items_[size_++] = value;
    return true;
  }
  T* emplace() { return size_ < Capacity ? &(items_[size_++] = T{}) : nullptr; }
  void clear() { size_ = 0; }
  void resize(std::size_t n) { size_ = static_cast<std::uint32_t>(n < Capacity ? n : Capacity); }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == Capacity; }
  static constexpr std::size_t capacity() { return Capacity; }
  T& operator[](std::size_t i) { return items_[i]; }
  const T& operator[](std::size_t i) const { return items_[i]; }
  T* begin() { return items_.data(); }
  T* end() { return items_.data() + size_; }
  const T* begin() const { return items_.data(); }
  const T* end() const { return items_.data() + size_; }
  T& back() { return items_[size_ - 1]; }

  // Serialisation sees only the live elements.
  std::uint32_t& sizeRef() { return size_; }
  const std::uint32_t& sizeRef() const { return size_; }

 private:
  std::array<T, Capacity> items_{};
  std::uint32_t size_ = 0;
};

}  // namespace trot
