#pragma once
// Lock-free "latest value" exchange between one writer and one reader (a triple buffer): the
// writer never blocks, the reader always gets the newest complete value. No allocation after
// construction. This is how cognition and motion talk.
#include <array>
#include <atomic>
#include <cstdint>

namespace trot {

template <class T>
class LatestValue {
 public:
  // Writer side: fill writeSlot(), then publish().
  T& writeSlot() { return slots_[writeIndex_]; }
  void publish() {
    const std::uint8_t previous = shared_.exchange(static_cast<std::uint8_t>(writeIndex_ | kFreshBit), std::memory_order_acq_rel);
    writeIndex_ = previous & kIndexMask;
  }
  void publish(const T& value) {
    writeSlot() = value;
    publish();
  }

  // Reader side: returns true when a newer value than the last read was taken into readSlot().
  bool update() {
    if ((shared_.load(std::memory_order_acquire) & kFreshBit) == 0) return false;
    const std::uint8_t previous = shared_.exchange(readIndex_, std::memory_order_acq_rel);
    readIndex_ = previous & kIndexMask;
    return true;
  }
  const T& readSlot() const { return slots_[readIndex_]; }

 private:
  static constexpr std::uint8_t kFreshBit = 0x4;
  static constexpr std::uint8_t kIndexMask = 0x3;
  std::array<T, 3> slots_{};
  std::uint8_t writeIndex_ = 0;
  std::uint8_t readIndex_ = 1;
  std::atomic<std::uint8_t> shared_{2};
};

}  // namespace trot
