#pragma once
// Plain devices that hold a value a backend sets, for backends that compute sensors in one
// place (null, sim, bridge).
#include <array>
#include <mutex>

#include "trot/hal/hal.hpp"

namespace trot::hal {

template <class Interface, class Value>
class HeldValue final : public Interface {
 public:
  Value read() override {
    std::lock_guard lock(mutex_);
    return value_;
  }
  void set(const Value& value) {
    std::lock_guard lock(mutex_);
    value_ = value;
  }

 private:
  std::mutex mutex_;
  Value value_{};
};

using HeldImu = HeldValue<Imu, ImuSample>;
using HeldDistanceSensors = HeldValue<DistanceSensors, PsdSample>;
using HeldButtons = HeldValue<Buttons, ButtonState>;

class HeldLeds final : public Leds {
 public:
  void write(const LedState& state) override {
    std::lock_guard lock(mutex_);
    state_ = state;
  }
  LedState state() {
    std::lock_guard lock(mutex_);
    return state_;
  }

 private:
  std::mutex mutex_;
  LedState state_{};
};

// The microphones of a backend that makes or receives its sound in blocks: a ring of the last
// kCapacity blocks (160 ms), filled by the backend and drained by the cognition loop. Storage is
// fixed at construction; neither side allocates.
class AudioQueue final : public Microphones {
 public:
  static constexpr std::size_t kCapacity = 8;
  bool read(AudioBlock& block) override {
    std::lock_guard lock(mutex_);
    if (count_ == 0) return false;
    block = blocks_[head_];
    head_ = (head_ + 1) % kCapacity;
    --count_;
    return true;
  }
  // Adds a block; when the ring is full the oldest block is dropped.
  void push(const AudioBlock& block) {
    std::lock_guard lock(mutex_);
    if (count_ == kCapacity) {
      head_ = (head_ + 1) % kCapacity;
      --count_;
      ++dropped_;
    }
    blocks_[(head_ + count_) % kCapacity] = block;
    ++count_;
  }
  std::uint64_t dropped() {
    std::lock_guard lock(mutex_);
    return dropped_;
  }

 private:
  std::mutex mutex_;
  std::array<AudioBlock, kCapacity> blocks_{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace trot::hal
