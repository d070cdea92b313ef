// The firmware executable's command line: version, stats JSON and config errors.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "firmware_fixture.hpp"

namespace {
struct Result {
  int status = 0;
  std::string out;
};
Result run(const std::string& args) {
  const std::string command = std::string(TROT_BINARY_DIR) + "/bin/trot-firmware " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) r.out += buffer.data();
  r.status = WEXITSTATUS(pclose(pipe));
  return r;
}
}  // namespace

TEST(FirmwareCli, VersionPrintsTheCommit) {
  const auto r = run("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("git "), std::string::npos) << r.out;
}

TEST(FirmwareCli, StatsPrintsJsonWithStages) {
  const auto r = run("--backend sim --lockstep --seed 1 --cycles 20 --stats --set log.level=off");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto json = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  EXPECT_TRUE(json.contains("stages"));
  EXPECT_EQ(json["loops"]["cognition"]["cycles"], 20);
}

TEST(FirmwareCli, ATeamTheGameControllerCannotHandleIsRefusedAtStartUp) {
  // The GameController and its TeamCommunicationMonitor know teams 1-100 only.
  const auto r = run("--backend null --lockstep --cycles 1 --team 101");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--team: Value 101 not in range 1 to 100"), std::string::npos) << r.out;
  EXPECT_EQ(run("--backend null --lockstep --cycles 1 --team 100 --set log.level=off").status, 0);
}

TEST(FirmwareCli, ConfigTypoStopsStartUpWithFileLineAndSuggestion) {
  const std::string path = trot::testing::tempPath("typo.yaml");
  std::ofstream(path) << "motion:\n  watchdog_ms: 250\n  watchdgo_ms: 300\n";
  const auto r = run("--backend null --lockstep --cycles 1 --scenario " + path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(path + ":3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("did you mean 'motion.watchdog_ms'"), std::string::npos) << r.out;
  std::ofstream(path) << "motion:\n  watchdog_ms: 1\n";
  const auto range = run("--backend null --lockstep --cycles 1 --scenario " + path);
  EXPECT_EQ(range.status, 2);
  EXPECT_NE(range.out.find("integer in [10, 10000]"), std::string::npos) << range.out;
  std::filesystem::remove(path);
}

// A device or a runaway file was read until the allocation failed: now each kind of file is
// capped and the start stops with the file's name.
TEST(FirmwareCli, AFileThatNeverEndsIsRefusedWithItsName) {
  const auto config = run("--backend null --lockstep --cycles 1 --robot-config /dev/zero");
  EXPECT_EQ(config.status, 2) << config.out;
  EXPECT_NE(config.out.find("/dev/zero: larger than the cap of"), std::string::npos) << config.out;
  for (const char* key : {"motion.robot_file", "vision.color_table"}) {
    const auto r =
        run(std::string("--backend null --lockstep --cycles 1 --set log.level=off --set ") + key + "=/dev/zero");
    EXPECT_EQ(r.status, 1) << key << r.out;
    EXPECT_NE(r.out.find("/dev/zero: larger than the cap of"), std::string::npos) << key << r.out;
  }
}

TEST(FirmwareCli, AKeyGivenTwiceNamesBothLines) {
  const std::string path = trot::testing::tempPath("twice.yaml");
  std::ofstream(path) << "motion:\n  watchdog_ms: 250\n  watchdog_ms: 300\n";
  const auto r = run("--backend null --lockstep --cycles 1 --scenario " + path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(path + ":3: key 'motion.watchdog_ms' is given twice (first at line 2)"), std::string::npos)
      << r.out;
  std::ofstream(path) << "motion:\n  watchdog_ms: 250\nmotion.watchdog_ms: 300\n";
  const auto dotted = run("--backend null --lockstep --cycles 1 --scenario " + path);
  EXPECT_EQ(dotted.status, 2);
  EXPECT_NE(dotted.out.find(path + ":3: key 'motion.watchdog_ms' is given twice (first at " + path + ":2)"),
            std::string::npos)
      << dotted.out;
  std::filesystem::remove(path);
}

// A robot without a colour table or motions looked as if it played: it starts only when told to
// run degraded, and says so in --stats.
TEST(FirmwareCli, AMissingColourTableOrMotionsStopsTheStartUnlessDegraded) {
  const std::string blind =
      "--backend null --lockstep --cycles 2 --set log.level=off --set vision.color_table=/nonexistent.ctab";
  const auto refused = run(blind);
  EXPECT_EQ(refused.status, 1) << refused.out;
  EXPECT_NE(refused.out.find("allow_no_color_table"), std::string::npos) << refused.out;
  const auto degraded = run(blind + " --degraded --stats");
  ASSERT_EQ(degraded.status, 0) << degraded.out;
  const auto json = nlohmann::json::parse(degraded.out.substr(degraded.out.find('{')));
  EXPECT_EQ(json["degraded"], nlohmann::json::array({"vision: no colour table"})) << json["degraded"].dump();
  const std::string empty = trot::testing::tempPath("no_motions");
  std::filesystem::create_directories(empty);
  const auto still = run("--backend null --lockstep --cycles 2 --set log.level=off --set motion.motion_dir=" + empty);
  EXPECT_EQ(still.status, 1) << still.out;
  EXPECT_NE(still.out.find("holds no .motion file"), std::string::npos) << still.out;
  std::filesystem::remove_all(empty);
}
