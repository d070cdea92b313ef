#pragma once
// Plain devices that hold a value a backend sets, for backends that compute sensors in one
// place (null, sim, bridge).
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

}  // namespace trot::hal
