#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "trot/framework/config.hpp"

namespace {
trot::ConfigSchema schema() {
  trot::ConfigSchema s;
  s.addInt("motion.watchdog_ms", 200, 10, 5000, "watchdog");
  s.addDouble("walk.speed", 0.2, 0.0, 1.0, "speed");
  s.addBool("log.enabled", true, "log");
  s.addString("log.level", "info", {"debug", "info", "warn"}, "level");
  return s;
}

std::string errorOf(trot::Config& config, const std::string& yaml) {
  try {
    config.applyYaml(yaml, "robot.yaml");
  } catch (const trot::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Config, LayersApplyInOrderAndRememberTheirSource) {
  const auto s = schema();
  trot::Config config(s);
  EXPECT_EQ(config.getInt("motion.watchdog_ms"), 200);
  EXPECT_EQ(config.source("motion.watchdog_ms"), "default");
  config.applyYaml("motion:\n  watchdog_ms: 300\n", "robot.yaml");
  config.applyYaml("walk.speed: 0.5\nmotion:\n  watchdog_ms: 400\n", "scenario.yaml");
  config.applyOverride("log.level=debug");
  EXPECT_EQ(config.getInt("motion.watchdog_ms"), 400);
  EXPECT_EQ(config.source("motion.watchdog_ms"), "scenario.yaml:3");
  EXPECT_DOUBLE_EQ(config.getDouble("walk.speed"), 0.5);
  EXPECT_EQ(config.getString("log.level"), "debug");
  EXPECT_EQ(config.source("log.level"), "command line");
}

TEST(Config, UnknownKeyNamesFileLineAndSuggestsTheRightOne) {
  const auto s = schema();
  trot::Config config(s);
  const std::string e = errorOf(config, "walk.speed: 0.3\nmotion:\n  watchdgo_ms: 300\n");
  EXPECT_NE(e.find("robot.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'motion.watchdgo_ms'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'motion.watchdog_ms'"), std::string::npos) << e;
}

TEST(Config, OutOfRangeNamesTheAllowedRange) {
  const auto s = schema();
  trot::Config config(s);
  const std::string e = errorOf(config, "motion:\n  watchdog_ms: 5\n");
  EXPECT_NE(e.find("robot.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("'motion.watchdog_ms'"), std::string::npos) << e;
  EXPECT_NE(e.find("integer in [10, 5000]"), std::string::npos) << e;
}

TEST(Config, WrongTypesAndChoicesAreRefused) {
  const auto s = schema();
  trot::Config config(s);
  EXPECT_NE(errorOf(config, "walk.speed: fast\n").find("not a number"), std::string::npos);
  EXPECT_NE(errorOf(config, "log.enabled: yes please\n").find("true or false"), std::string::npos);
  EXPECT_NE(errorOf(config, "log.level: loud\n").find("one of debug, info, warn"), std::string::npos);
  EXPECT_NE(errorOf(config, "motion.watchdog_ms: 2.5\n").find("not an integer"), std::string::npos);
  EXPECT_NE(errorOf(config, "motion: [1, 2]\n").find("expected a single value"), std::string::npos);
  EXPECT_NE(errorOf(config, "motion: {watchdog_ms: 3\n").find("YAML syntax error"), std::string::npos);
}

TEST(Config, ABadFileChangesNothing) {
  const auto s = schema();
  trot::Config config(s);
  EXPECT_FALSE(errorOf(config, "walk.speed: 0.7\nmotion.watchdog_ms: 1\n").empty());
  EXPECT_DOUBLE_EQ(config.getDouble("walk.speed"), 0.2);
}

TEST(Config, OverrideErrorsAndMissingFiles) {
  const auto s = schema();
  trot::Config config(s);
  EXPECT_THROW(config.applyOverride("novalue"), trot::ConfigError);
  EXPECT_THROW(config.applyOverride("walk.sped=0.1"), trot::ConfigError);
  EXPECT_THROW(config.applyFile("/nonexistent/robot.yaml"), trot::ConfigError);
}

TEST(Config, DumpIsValidConfigThatRoundTrips) {
  const auto s = schema();
  trot::Config config(s);
  config.applyOverride("walk.speed=0.25");
  config.applyOverride("log.level=warn");
  trot::Config copy(s);
  copy.applyYaml(config.dump(), "dump");
  EXPECT_DOUBLE_EQ(copy.getDouble("walk.speed"), 0.25);
  EXPECT_EQ(copy.getString("log.level"), "warn");
}

// The fuzzer's find: a list as a key threw yaml-cpp's conversion error out of applyYaml.
TEST(Config, AListAsAKeyIsAFileLineErrorAndChangesNothing) {
  const auto s = schema();
  trot::Config config(s);
  const std::string e = errorOf(config, "motion:\n  watchdog_ms: 300\n  [1, 2]: 3\n");
  EXPECT_NE(e.find("robot.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("a key must be a name (under 'motion')"), std::string::npos) << e;
  EXPECT_EQ(config.getInt("motion.watchdog_ms"), 200);
}
