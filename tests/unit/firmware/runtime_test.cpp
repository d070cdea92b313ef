#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <thread>
#include <vector>

#include "firmware_fixture.hpp"
#include "trot/firmware/replay.hpp"
#include "trot/representations/motion.hpp"
#include "trot/util/crc32.hpp"

namespace {
// FNV-1a over the whole file. (Not CRC-32: every frame ends in its own CRC, and CRC-32 over a
// message followed by its CRC is a constant, so whole-file CRCs of two different logs collide.)
std::uint64_t fileCrc(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::uint64_t hash = 1469598103934665603ULL;
  for (char c : bytes) hash = (hash ^ static_cast<std::uint8_t>(c)) * 1099511628211ULL;
  return bytes.empty() ? 0 : hash;
}

std::uint64_t runAndHash(std::uint64_t seed, const std::string& name) {
  const std::string path = trot::testing::tempPath(name);
  {
    trot::testing::LockstepFirmware firmware("null", seed, path);
    firmware.runtime->runLockstep(60);
  }
  const std::uint64_t crc = fileCrc(path);
  std::filesystem::remove(path);
  return crc;
}
// The null backend on the monotonic clock, for the real-time runs.
std::unique_ptr<trot::hal::Backend> realTimeNullBackend() {
  trot::hal::BackendOptions options;
  options.kind = "null";
  options.lockstep = false;
  std::string error;
  return trot::hal::makeBackend(options, error);
}

}  // namespace

TEST(Runtime, LockstepRunsEightMotionCyclesPerCognitionCycle) {
  trot::testing::LockstepFirmware firmware;
  firmware.runtime->runLockstep(25);
  EXPECT_EQ(firmware.runtime->cognitionCycles(), 25U);
  EXPECT_EQ(firmware.runtime->motionCycles(), 200U);
}

TEST(Runtime, StatsJsonHasPerStageOverrunsAndSlips) {
  trot::testing::LockstepFirmware firmware;
  firmware.runtime->runLockstep(5);
  const auto stats = firmware.runtime->statsJson();
  ASSERT_TRUE(stats.contains("stages"));
  ASSERT_TRUE(stats["stages"].contains("cognition.ImageStatistics"));
  ASSERT_TRUE(stats["stages"].contains("motion.MotionControl"));
  for (const auto& [name, stage] : stats["stages"].items()) {
    EXPECT_TRUE(stage.contains("overruns")) << name;
    EXPECT_TRUE(stage.contains("slips")) << name;
    EXPECT_EQ(stage["runs"].get<std::uint64_t>(), stage["loop"] == "cognition" ? 5U : 40U) << name;
  }
  EXPECT_EQ(stats["loops"]["cognition"]["cycles"], 5);
}

TEST(Runtime, SameSeedSameLogDifferentSeedDifferentLog) {
  // The null backend has no randomness of its own, so use the simulated world for this.
  const std::string a = trot::testing::tempPath("det_a.log");
  const std::string b = trot::testing::tempPath("det_b.log");
  const std::string c = trot::testing::tempPath("det_c.log");
  for (const auto& [path, seed] : {std::pair{a, 1ULL}, std::pair{b, 1ULL}, std::pair{c, 2ULL}}) {
    trot::testing::LockstepFirmware firmware("sim", seed, path);
    firmware.runtime->runLockstep(60);
  }
  EXPECT_EQ(fileCrc(a), fileCrc(b));
  EXPECT_NE(fileCrc(a), fileCrc(c));
  for (const auto& p : {a, b, c}) std::filesystem::remove(p);
  EXPECT_EQ(runAndHash(3, "null_a.log"), runAndHash(3, "null_b.log"));
}

TEST(Runtime, ReplayReproducesEveryOutputBitForBit) {
  const std::string path = trot::testing::tempPath("replay.log");
  {
    trot::testing::LockstepFirmware firmware("sim", 5, path);
    firmware.runtime->runLockstep(40);
  }
  const auto report = trot::firmware::replayLog(path);
  EXPECT_EQ(report.cycles, 40U);
  EXPECT_EQ(report.verified, 40U);
  EXPECT_EQ(report.mismatches, 0U) << "first mismatch at cycle " << report.firstMismatchCycle << " in "
                                   << report.firstMismatch;
  EXPECT_TRUE(report.logComplete);
  std::filesystem::remove(path);
}

TEST(Runtime, ReplayDetectsATamperedOutput) {
  const std::string path = trot::testing::tempPath("tamper.log");
  {
    trot::testing::LockstepFirmware firmware("sim", 5, path);
    firmware.runtime->runLockstep(10);
  }
  // Rewrite one MotionRequest byte inside frame 5 and fix up its CRC, so only replay can tell.
  auto log = trot::firmware::readCycleLog(path);
  std::vector<std::uint8_t> bytes = log.bytes;
  const auto& frame = log.frames[5];
  trot::firmware::DecodedCycle cycle;
  ASSERT_TRUE(trot::firmware::decodeCycle(frame.payload, frame.size, cycle));
  const trot::firmware::LogSection* request = nullptr;
  for (const auto& s : cycle.sections)
    if (s.name == "MotionRequest") request = &s;
  ASSERT_NE(request, nullptr);
  const std::size_t at = static_cast<std::size_t>(request->data - log.bytes.data()) + 2;
  bytes[at] ^= 0x40;
  const std::uint32_t crc = trot::crc32(bytes.data() + frame.offset + 8, frame.size + 1);
  std::memcpy(bytes.data() + frame.offset + 9 + frame.size, &crc, 4);
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  const auto report = trot::firmware::replayLog(path);
  EXPECT_EQ(report.mismatches, 1U);
  EXPECT_EQ(report.firstMismatchCycle, 4);
  EXPECT_EQ(report.firstMismatch, "MotionRequest");
  std::filesystem::remove(path);
}

TEST(Runtime, WatchdogTakesTheSafeStanceWhenCognitionStallsAndRecovers) {
  trot::testing::LockstepFirmware firmware("null");
  firmware.runtime->runLockstep(10);
  EXPECT_EQ(firmware.runtime->watchdogTrips(), 0U);
  // Cognition stalls: only motion runs for 300 ms (60 steps of 5 ms), past the 200 ms deadline.
  for (int i = 0; i < 60; ++i) {
    ASSERT_TRUE(firmware.backend->advance());
    ASSERT_TRUE(firmware.runtime->motionCycle());
  }
  EXPECT_EQ(firmware.runtime->watchdogTrips(), 1U);
  const auto& info = firmware.runtime->motionPipeline().blackboard().get<trot::MotionInfo>();
  EXPECT_EQ(info.kind, trot::MotionKind::SafeStance);
  EXPECT_TRUE(firmware.runtime->statsJson()["watchdog"]["active"].get<bool>());
  // Cognition resumes: fresh requests end the safe stance, and the trip count stays.
  firmware.runtime->runLockstep(firmware.runtime->cognitionCycles() + 3);
  EXPECT_EQ(firmware.runtime->motionPipeline().blackboard().get<trot::MotionInfo>().kind, trot::MotionKind::Stand);
  EXPECT_FALSE(firmware.runtime->statsJson()["watchdog"]["active"].get<bool>());
  EXPECT_EQ(firmware.runtime->watchdogTrips(), 1U);
}

TEST(Runtime, RealTimeModeRunsBothLoopsOnTheMonotonicClock) {
  auto backend = realTimeNullBackend();
  ASSERT_TRUE(backend);
  const auto schema = trot::firmware::makeConfigSchema();
  trot::Config config(schema);
  trot::firmware::Runtime runtime(config, *backend, {});
  std::atomic<bool> stop{false};
  const auto report = runtime.runRealtime(5, stop);
  EXPECT_EQ(runtime.cognitionCycles(), 5U);
  EXPECT_GE(runtime.motionCycles(), 30U);  // about eight per frame
  // Without privileges these are refused; either way the report says which.
  EXPECT_TRUE(report.schedFifo || !report.schedFifoError.empty());
  EXPECT_TRUE(report.memoryLocked || !report.memoryLockError.empty());
}

// Frame timestamps and now() count from the same start: a run that starts a while after the
// backend was made (a robot loading its behaviours) does not count every cycle as a slip. The
// bounds leave room for a host busy with other tests (preemption slips a cycle too); the fault
// this guards against slips all 25.
TEST(Runtime, AnIdleRealTimeRunDoesNotSlip) {
  auto backend = realTimeNullBackend();
  ASSERT_TRUE(backend);
  const auto schema = trot::firmware::makeConfigSchema();
  trot::Config config(schema);
  config.applyOverride("behavior.engine=builtin");
  trot::firmware::Runtime runtime(config, *backend, {});
  usleep(200'000);  // start-up, before the loops run
  std::atomic<bool> stop{false};
  runtime.runRealtime(25, stop);
  const auto loops = runtime.statsJson()["loops"];
  EXPECT_EQ(loops["cognition"]["cycles"].get<std::uint64_t>(), 25U);
  EXPECT_LT(loops["cognition"]["slips"].get<std::uint64_t>(), 20U) << loops.dump();
  EXPECT_LT(loops["motion"]["slips"].get<std::uint64_t>(), loops["motion"]["cycles"].get<std::uint64_t>() * 4 / 5)
      << loops.dump();
}

// A flood on both ports from another local address (a thread sending as fast as it can) while
// the GameController sends at 100 Hz: one cycle reads no more than
// network.max_datagrams_per_cycle, what it read but could not keep is counted, and once the
// receiver obeys the GameController its port takes that source only, so its packets still arrive.
TEST(Runtime, AUdpFloodIsCappedPerCycleCountedAndCannotDrownTheGameController) {
  trot::sim::registerBackends();
  const auto schema = trot::firmware::makeConfigSchema();
  trot::Config config(schema);
  const int gcPort = 20000 + static_cast<int>(getpid() % 10000);
  const int teamBase = 40000 + static_cast<int>(getpid() % 10000);
  config.applyOverride("network.gamecontroller_port=" + std::to_string(gcPort));
  config.applyOverride("network.team_port_base=" + std::to_string(teamBase));
  config.applyOverride("network.max_datagrams_per_cycle=32");
  config.applyOverride("behavior.engine=builtin");
  trot::hal::BackendOptions options;
  options.kind = "sim";
  options.lockstep = false;
  options.team = 5;
  std::string error;
  auto backend = trot::hal::makeBackend(options, error);
  ASSERT_TRUE(backend) << error;
  trot::firmware::RuntimeOptions runtimeOptions;
  runtimeOptions.team = 5;
  trot::firmware::Runtime runtime(config, *backend, runtimeOptions);
  std::ifstream in(std::string(TROT_SOURCE_DIR) + "/tests/data/gamecontroller/v15_playing.bin", std::ios::binary);
  std::vector<std::uint8_t> packet((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(packet.size(), 5U);
  auto sender = [](const char* from) {
    const int fd = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in self{};
    self.sin_family = AF_INET;
    inet_pton(AF_INET, from, &self.sin_addr);
    bind(fd, reinterpret_cast<sockaddr*>(&self), sizeof self);
    return fd;
  };
  auto to = [](int port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    return a;
  };
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> flooded{0};
  std::atomic<std::uint64_t> gcSent{0};
  std::thread gameController([&] {
    const int fd = sender("127.0.0.1");
    const sockaddr_in a = to(gcPort);
    for (std::uint8_t number = 0; !stop.load(); ++number) {
      packet[5] = number;
      if (sendto(fd, packet.data(), packet.size(), 0, reinterpret_cast<const sockaddr*>(&a), sizeof a) > 0)
        gcSent.fetch_add(1);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    close(fd);
  });
  std::thread flood([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(400));  // the GameController is obeyed by then
    const int fd = sender("127.0.0.2");
    std::array<std::uint8_t, 200> junk{};
    for (std::size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<std::uint8_t>(i * 7);
    const sockaddr_in gc = to(gcPort);
    const sockaddr_in team = to(teamBase + 5);
    for (std::uint64_t i = 0; !stop.load(); ++i) {
      const sockaddr_in& a = i % 2 == 0 ? gc : team;
      if (sendto(fd, junk.data(), junk.size(), 0, reinterpret_cast<const sockaddr*>(&a), sizeof a) > 0)
        flooded.fetch_add(1);
    }
    close(fd);
  });
  runtime.runRealtime(50, stop);
  stop = true;
  flood.join();
  gameController.join();
  const auto stats = runtime.statsJson();
  const auto cycles = stats["loops"]["cognition"]["cycles"].get<std::uint64_t>();
  const auto& inbox = stats["inbox"];
  EXPECT_GT(flooded.load(), 10U * cycles);
  EXPECT_LE(inbox["received"].get<std::uint64_t>(), 32U * cycles) << inbox.dump();
  EXPECT_GT(inbox["cap_hits"].get<std::uint64_t>(), 0U) << inbox.dump();
  EXPECT_GT(inbox["overflowed"].get<std::uint64_t>(), 0U) << inbox.dump();
  const auto accepted = stats["gamecontroller"]["accepted"].get<std::uint64_t>();
  std::printf("GameController packets: %llu sent, %llu obeyed; %llu flood datagrams\n",
              static_cast<unsigned long long>(gcSent.load()), static_cast<unsigned long long>(accepted),
              static_cast<unsigned long long>(flooded.load()));
  EXPECT_GT(static_cast<double>(accepted), 0.6 * static_cast<double>(gcSent.load())) << stats["gamecontroller"].dump();
}
