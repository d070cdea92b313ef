#pragma once
// The cognition loop's liveness watchdog, the last line behind the stage budgets and the Lua
// sandbox: a thread of its own (at the highest real-time priority the process may take) sees
// the loop beat once per iteration; when no beat came for its bound the loop is stuck inside a
// cycle, and the watchdog reports it and aborts the process, so a supervisor restarts it. A
// stuck loop never reads its stop flag either: the abort also ends a process that a signal
// asked to stop. Under systemd (NOTIFY_SOCKET set) it sends READY=1 at start and WATCHDOG=1
// while the loop beats, for a unit with WatchdogSec= (deploy/README.md).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace trot::firmware {

class LivenessWatchdog {
 public:
  // What happens when the loop is stuck: by default, the message to stderr and abort().
  using OnStuck = std::function<void(const std::string& message)>;
  explicit LivenessWatchdog(std::chrono::milliseconds bound, OnStuck onStuck = {});
  ~LivenessWatchdog();
  LivenessWatchdog(const LivenessWatchdog&) = delete;
  LivenessWatchdog& operator=(const LivenessWatchdog&) = delete;

  // After each iteration of the loop, with the cycles done so far.
  void beat(std::uint64_t cycles);
  std::uint64_t trips() const { return trips_.load(); }

 private:
  void watch();
  static std::int64_t nowNs();

  std::chrono::milliseconds bound_;
  OnStuck onStuck_;
  std::atomic<std::int64_t> lastBeatNs_;
  std::atomic<std::uint64_t> cycles_{0};
  std::atomic<std::uint64_t> trips_{0};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool quit_ = false;
  std::thread thread_;
};

// sd_notify(3)'s protocol, without libsystemd: one datagram to $NOTIFY_SOCKET. False when the
// variable is unset (not under systemd) or the send failed.
bool notifySupervisor(const char* state);

}  // namespace trot::firmware
