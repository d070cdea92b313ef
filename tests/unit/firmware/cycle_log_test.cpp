#include "trot/firmware/cycle_log.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "firmware_fixture.hpp"
#include "trot/firmware/replay.hpp"

TEST(CycleLog, WrittenFramesReadBackAndATornTailIsReported) {
  const std::string path = trot::testing::tempPath("frames.log");
  {
    trot::firmware::CycleLogWriter writer;
    std::string error;
    ASSERT_TRUE(writer.open(path, 1024, error)) << error;
    for (int i = 0; i < 3; ++i) {
      std::uint8_t* payload = writer.begin(trot::firmware::FrameKind::Cognition);
      for (int k = 0; k < 100; ++k) payload[k] = static_cast<std::uint8_t>(i + k);
      ASSERT_TRUE(writer.finish(100));
    }
    EXPECT_FALSE(writer.finish(5000));  // larger than the frame buffer: refused, counted
    EXPECT_EQ(writer.failures(), 1U);
  }
  auto log = trot::firmware::readCycleLog(path);
  ASSERT_EQ(log.frames.size(), 3U);
  EXPECT_TRUE(log.complete);
  EXPECT_EQ(log.frames[2].payload[0], 2);
  // Cut the last frame in half: the first two survive, and the reader says where it stopped.
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 50);
  log = trot::firmware::readCycleLog(path);
  EXPECT_EQ(log.frames.size(), 2U);
  EXPECT_FALSE(log.complete);
  EXPECT_NE(log.stopReason.find("torn frame at byte 226"), std::string::npos) << log.stopReason;
  // A flipped bit inside a frame is caught by its CRC.
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(130);
    f.put('\x7f');
  }
  log = trot::firmware::readCycleLog(path);
  EXPECT_EQ(log.frames.size(), 1U);
  EXPECT_NE(log.stopReason.find("CRC mismatch"), std::string::npos) << log.stopReason;
  std::filesystem::remove(path);
}

TEST(CycleLog, SigkillLeavesALogReadableUpToTheLastCompleteFrame) {
  const std::string path = trot::testing::tempPath("killed.log");
  const std::string firmware = std::string(TROT_BINARY_DIR) + "/bin/trot-firmware";
  ASSERT_TRUE(std::filesystem::exists(firmware)) << firmware;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Runs until killed: lockstep with no cycle limit.
    execl(firmware.c_str(), firmware.c_str(), "--backend", "sim", "--lockstep", "--seed", "4", "--log", path.c_str(),
          "--set", "log.level=off", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until a good number of frames is on disk, then kill mid-write.
  for (int i = 0; i < 200 && (!std::filesystem::exists(path) || std::filesystem::file_size(path) < 3'000'000); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(kill(child, SIGKILL), 0);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const auto log = trot::firmware::readCycleLog(path);
  ASSERT_GT(log.frames.size(), 20U);
  // Every frame the reader returns is whole (CRC checked); replay agrees with all of them.
  const auto report = trot::firmware::replayLog(path);
  EXPECT_EQ(report.cycles + 1, log.frames.size());
  EXPECT_EQ(report.mismatches, 0U);
  EXPECT_EQ(report.verified, report.cycles);
  std::filesystem::remove(path);
}

namespace {
void writeFrames(trot::firmware::CycleLogWriter& writer, int first, int count, int& written) {
  for (int i = first; i < first + count; ++i) {
    std::uint8_t* payload = writer.begin(trot::firmware::FrameKind::Cognition);
    for (int k = 0; k < 100; ++k) payload[k] = static_cast<std::uint8_t>(i);
    if (writer.finish(100)) ++written;
  }
}
}  // namespace

// A full disk, made with the file size limit: the torn frame is cut off, later frames are
// dropped while writes fail and follow the last whole frame once they succeed again.
TEST(CycleLog, AFullDiskCostsFramesButNeverTheLogsShape) {
  const std::string path = trot::testing::tempPath("full.log");
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG
  int written = 0;
  {
    trot::firmware::CycleLogWriter writer;
    std::string error;
    ASSERT_TRUE(writer.open(path, 1024, error)) << error;
    writeFrames(writer, 0, 10, written);
    rlimit full = saved;
    full.rlim_cur = 10 * 113 + 50;  // the 11th frame tears half way
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &full), 0);
    writeFrames(writer, 10, 5, written);
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &saved), 0);  // space again
    writeFrames(writer, 15, 5, written);
    EXPECT_EQ(writer.failures(), 5U);
  }
  std::signal(SIGXFSZ, previous);
  EXPECT_EQ(written, 15);
  const auto log = trot::firmware::readCycleLog(path);
  EXPECT_TRUE(log.complete) << log.stopReason;
  ASSERT_EQ(log.frames.size(), 15U);
  EXPECT_EQ(log.frames[9].payload[0], 9);
  EXPECT_EQ(log.frames[10].payload[0], 15);
  std::filesystem::remove(path);
}

// A corrupt stretch in the middle: the reader finds the next frame by its magic and CRC, and
// says the log is not whole.
TEST(CycleLog, TheReaderResyncsAfterACorruptStretch) {
  const std::string path = trot::testing::tempPath("resync.log");
  {
    trot::firmware::CycleLogWriter writer;
    std::string error;
    ASSERT_TRUE(writer.open(path, 1024, error)) << error;
    int written = 0;
    writeFrames(writer, 0, 6, written);
  }
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(2 * 113 + 20);  // inside frame 2
    f.put('\x55');
    f.seekp(2 * 113 + 1);  // and its magic
    f.put('\x00');
  }
  const auto log = trot::firmware::readCycleLog(path);
  EXPECT_FALSE(log.complete);
  ASSERT_EQ(log.frames.size(), 5U);
  EXPECT_EQ(log.frames[2].payload[0], 3);
  EXPECT_EQ(log.skippedBytes, 113U);
  EXPECT_EQ(log.resyncs, 1U);
  EXPECT_NE(log.stopReason.find("bad frame magic at byte 226"), std::string::npos) << log.stopReason;
  std::filesystem::remove(path);
}
