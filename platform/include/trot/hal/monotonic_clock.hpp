#pragma once
// CLOCK_MONOTONIC in nanoseconds: the one place backends and the bridge read real time (for
// pacing, deadlines and measuring cost; never for decisions in lockstep).
#include <ctime>

#include "trot/hal/types.hpp"

namespace trot::hal {
inline TimeNs monotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<TimeNs>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}
}  // namespace trot::hal
