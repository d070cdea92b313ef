// The liveness watchdog: quiet while the loop beats, fires once the loop is stuck past its
// bound, and speaks systemd's notify protocol.
#include "trot/firmware/liveness.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

namespace {
using namespace std::chrono_literals;
using trot::firmware::LivenessWatchdog;

TEST(Liveness, QuietWhileTheLoopBeatsAndFiresWhenItIsStuck) {
  std::atomic<int> fired{0};
  std::string message;
  LivenessWatchdog watchdog(150ms, [&](const std::string& m) {
    message = m;
    fired.fetch_add(1);
  });
  auto stuck = std::chrono::steady_clock::now();
  for (int i = 1; i <= 30; ++i) {
    watchdog.beat(static_cast<std::uint64_t>(i));
    stuck = std::chrono::steady_clock::now();
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_EQ(fired.load(), 0);
  // The loop is stuck in cycle 31 since its last beat: the watchdog fires within its bound and a
  // check step.
  while (fired.load() == 0 && std::chrono::steady_clock::now() - stuck < 5s) std::this_thread::sleep_for(5ms);
  const auto after = std::chrono::steady_clock::now() - stuck;
  EXPECT_EQ(fired.load(), 1);
  EXPECT_GE(after, 150ms);
  EXPECT_LT(after, 1500ms);
  EXPECT_NE(message.find("after cycle 30"), std::string::npos) << message;
  EXPECT_NE(message.find("cognition.liveness_ms = 150"), std::string::npos) << message;
}

TEST(Liveness, TellsSystemdItIsReadyAndAlive) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("trot_notify_" + std::to_string(getpid()))).string();
  const int fd = socket(AF_UNIX, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  path.copy(address.sun_path, sizeof address.sun_path - 1);
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  timeval timeout{2, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  setenv("NOTIFY_SOCKET", path.c_str(), 1);
  std::string seen;
  {
    LivenessWatchdog watchdog(200ms, [](const std::string&) {});
    for (int i = 1; i <= 20; ++i) {
      watchdog.beat(static_cast<std::uint64_t>(i));
      std::this_thread::sleep_for(10ms);
    }
  }
  char buffer[64];
  for (;;) {
    const ssize_t n = recv(fd, buffer, sizeof buffer, MSG_DONTWAIT);
    if (n <= 0) break;
    seen += std::string(buffer, static_cast<std::size_t>(n)) + ";";
  }
  unsetenv("NOTIFY_SOCKET");
  close(fd);
  std::filesystem::remove(path);
  EXPECT_EQ(seen.rfind("READY=1;", 0), 0U) << seen;
  EXPECT_NE(seen.find("WATCHDOG=1;"), std::string::npos) << seen;
  EXPECT_NE(seen.find("STOPPING=1;"), std::string::npos) << seen;
}

TEST(Liveness, WithoutSystemdNothingIsSent) {
  unsetenv("NOTIFY_SOCKET");
  EXPECT_FALSE(trot::firmware::notifySupervisor("READY=1"));
}
}  // namespace
