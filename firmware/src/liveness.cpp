#include "trot/firmware/liveness.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace trot::firmware {

bool notifySupervisor(const char* state) {
  const char* path = std::getenv("NOTIFY_SOCKET");
  if (path == nullptr || path[0] == '\0') return false;
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  const std::size_t n = std::strlen(path);
  if (n >= sizeof address.sun_path) return false;
  std::memcpy(address.sun_path, path, n);
  if (address.sun_path[0] == '@') address.sun_path[0] = '\0';  // an abstract socket
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  const auto length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + n);
  const bool sent =
      ::sendto(fd, state, std::strlen(state), MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&address), length) >= 0;
  ::close(fd);
  return sent;
}

LivenessWatchdog::LivenessWatchdog(std::chrono::milliseconds bound, OnStuck onStuck)
    : bound_(bound), onStuck_(std::move(onStuck)), lastBeatNs_(nowNs()) {
  if (!onStuck_) {
    onStuck_ = [](const std::string& message) {
      std::fprintf(stderr, "trot-firmware: %s; aborting\n", message.c_str());
      std::fflush(stderr);
      std::abort();
    };
  }
  notifySupervisor("READY=1");
  thread_ = std::thread([this] { watch(); });
}

LivenessWatchdog::~LivenessWatchdog() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
  notifySupervisor("STOPPING=1");
}

std::int64_t LivenessWatchdog::nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void LivenessWatchdog::beat(std::uint64_t cycles) {
  cycles_.store(cycles, std::memory_order_relaxed);
  lastBeatNs_.store(nowNs(), std::memory_order_release);
}

void LivenessWatchdog::watch() {
  // Above both loops (cognition 50, motion 60): a loop spinning under SCHED_FIFO must not starve
  // its watchdog. Refused without the privilege, like the loops' priorities.
  sched_param param{};
  param.sched_priority = 70;
  pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  const auto step = std::max(std::chrono::milliseconds(1), std::min(bound_ / 4, std::chrono::milliseconds(250)));
  const std::int64_t boundNs = std::chrono::duration_cast<std::chrono::nanoseconds>(bound_).count();
  std::int64_t lastNotified = 0;
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, step, [this] { return quit_; })) {
    const std::int64_t beat = lastBeatNs_.load(std::memory_order_acquire);
    const std::int64_t silent = nowNs() - beat;
    if (silent > boundNs) {
      trips_.fetch_add(1);
      onStuck_("cognition has not finished a cycle for " + std::to_string(silent / 1000000) +
               " ms (liveness bound cognition.liveness_ms = " + std::to_string(bound_.count()) + " ms), after cycle " +
               std::to_string(cycles_.load()));
      lastBeatNs_.store(nowNs());  // an onStuck that returns (tests) is called once per bound
    } else if (beat != lastNotified) {
      notifySupervisor("WATCHDOG=1");
      lastNotified = beat;
    }
  }
}

}  // namespace trot::firmware
