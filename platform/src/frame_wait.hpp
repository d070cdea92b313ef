#pragma once
// How a backend hands its newest frame to a loop, shared by the backends that produce frames on
// their own (paced: null, sim) and the bridge: take a frame only if it is newer than the last one
// read; in lockstep never block (the driver brought the frame in before asking); in real time
// wait on the backend's condition variable until a frame comes, the producer stops, or the
// deadline (robot time) passes.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

#include "trot/hal/types.hpp"

namespace trot::hal {

template <class Frame>
bool takeIfNewer(const Frame& latest, std::uint64_t& readSequence, Frame& out) {
  if (latest.sequence <= readSequence) return false;
  out = latest;
  readSequence = latest.sequence;
  return true;
}

// `take` and `stopped` run with the lock held; `now` gives robot time.
template <class Take, class Stopped, class Now>
bool waitForFrame(std::unique_lock<std::mutex>& lock, std::condition_variable& changed, bool lockstep, TimeNs deadline,
                  Take take, Stopped stopped, Now now) {
  if (lockstep) return take();
  while (!take()) {
    if (stopped()) return false;
    const TimeNs remaining = deadline - now();
    if (remaining <= 0) return false;
    changed.wait_for(lock, std::chrono::nanoseconds(remaining));
  }
  return true;
}

}  // namespace trot::hal
