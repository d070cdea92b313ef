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
