#include "trot/behaviors/trap_learner.hpp"

namespace trot::learning {
namespace {
constexpr float kMinTrace = 1e-3F;  // traces below this are dropped: their updates are negligible
}

void TrapTraces::decay(double factor) {
  if (factor <= 0.0) {
    size_ = 0;
    return;
  }
  int kept = 0;
  for (int i = 0; i < size_; ++i) {
    const float v = static_cast<float>(value_[static_cast<std::size_t>(i)] * factor);
    if (v < kMinTrace) continue;
    index_[static_cast<std::size_t>(kept)] = index_[static_cast<std::size_t>(i)];
    value_[static_cast<std::size_t>(kept++)] = v;
  }
  size_ = kept;
}

void TrapTraces::set(std::span<const std::uint32_t> tiles, float value) {
  for (const std::uint32_t tile : tiles) {
    int i = 0;
    while (i < size_ && index_[static_cast<std::size_t>(i)] != tile) ++i;
    if (i == size_) {
      if (value == 0.0F || size_ == kCapacity)
        continue;  // full: the oldest traces keep their place  // full: the oldest traces keep their place
      index_[static_cast<std::size_t>(size_++)] = tile;
    }
    value_[static_cast<std::size_t>(i)] = value;
  }
}

void TrapTraces::apply(std::span<float> theta, double step) const {
  for (int i = 0; i < size_; ++i)
    theta[index_[static_cast<std::size_t>(i)]] += static_cast<float>(step * value_[static_cast<std::size_t>(i)]);
}

}  // namespace trot::learning
