// The Vision module end to end on a crafted frame, with and without a colour table, and the
// rule that a frame costs no heap allocation. Global operator new is replaced in this test
// binary to count allocations; the replacement only counts, it changes nothing else.
#include "trot/vision/vision_module.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>

#include "counting_new.hpp"
#include "trot/framework/config.hpp"
#include "trot/framework/field_model.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/percepts.hpp"
#include "trot/vision/color_table_file.hpp"
#include "vision_test_support.hpp"

namespace trot::vision {
namespace {

struct Harness {
  Blackboard blackboard;
  Declarations declarations;
  std::unique_ptr<Module> module;
  testing::TestImage image{208, 160, SymbolicColor::None};

  explicit Harness(const std::string& tablePath, bool degraded = false, const std::string& dimTablePath = "") {
    VisionParameters p;
    p.colorTablePath = tablePath;
    p.allowNoColorTable = degraded;
    p.dimColorTablePath = dimTablePath;
    p.dimLumaBelow = 60.0F;
    p.normalLumaAbove = 80.0F;
    p.lightSwitchFrames = 2;
    module = makeVision(p);
    module->declare(declarations);
    declarations.createAll(blackboard);
    module->start(blackboard);
    image.rect(0, 80, 207, 159, SymbolicColor::Green);
    image.disc(100.0F, 120.0F, 8.0F, SymbolicColor::Orange);
    auto& camera = blackboard.get<CameraImage>();
    camera.yuyv = image.data();
    camera.width = 208;
    camera.height = 160;
  }
  void run() {
    const ModuleContext context(blackboard, declarations, module->name());
    module->run(context);
  }
};

// One file per test process: ctest runs these tests in parallel, and with a shared name one test
// could read the table while another rewrites it.
std::string writeTable() {
  const auto path =
      (std::filesystem::temp_directory_path() / ("trot_vision_module_" + std::to_string(getpid()) + ".ctab")).string();
  saveColorTable(path, testing::paletteTable());
  return path;
}

TEST(VisionModule, WithoutATableItRefusesToStart) {
  EXPECT_THROW(Harness("/nonexistent/table.ctab"), ColorTableError);
  const auto broken =
      (std::filesystem::temp_directory_path() / ("trot_broken_" + std::to_string(getpid()) + ".ctab")).string();
  std::ofstream(broken) << "not a colour table";
  try {
    Harness h(broken);
    ADD_FAILURE() << "a broken table started";
  } catch (const ColorTableError& e) {
    EXPECT_NE(std::string(e.what()).find("allow_no_color_table"), std::string::npos) << e.what();
  }
  std::filesystem::remove(broken);
  EXPECT_THROW(Harness("/dev/zero"), ColorTableError);
}

TEST(VisionModule, DegradedWithoutATableItRunsAndReportsNothing) {
  Harness h("/nonexistent/table.ctab", true);
  h.run();
  EXPECT_FALSE(h.blackboard.get<BallPercept>().seen);
  EXPECT_NE(h.module->statsJson().find("\"table_loaded\": false"), std::string::npos);
}

TEST(VisionModule, FindsTheBallWithATable) {
  Harness h(writeTable());
  h.run();
  const auto& ball = h.blackboard.get<BallPercept>();
  ASSERT_TRUE(ball.seen);
  EXPECT_NEAR(ball.centerPx.x, 100.0F, 1.0F);
  EXPECT_GT(ball.distanceMm, 0.0F);
}

TEST(VisionModule, NoAllocationPerFrame) {
  Harness h(writeTable());
  h.run();  // warm-up
  std::uint64_t allocations = 0;
  {
    const trot::testing::AllocationCounter counter;
    for (int i = 0; i < 200; ++i) h.run();
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_TRUE(h.blackboard.get<BallPercept>().seen);
}

// The dim table here knows no colour, so the ball vanishes exactly while it is in use.
TEST(VisionModule, SwitchesToTheDimTableByMeanLumaWithHysteresis) {
  const auto dim =
      (std::filesystem::temp_directory_path() / ("trot_vision_dim_" + std::to_string(getpid()) + ".ctab")).string();
  saveColorTable(dim, ColorTable{});
  Harness h(writeTable(), false, dim);
  auto& summary = h.blackboard.get<ImageSummary>();
  const auto ballWith = [&](std::uint32_t meanY) {
    summary.meanY = meanY;
    h.run();
    return h.blackboard.get<BallPercept>().seen;
  };
  EXPECT_TRUE(ballWith(100));
  EXPECT_TRUE(ballWith(50));  // one dark frame: not yet
  EXPECT_TRUE(ballWith(100));
  EXPECT_TRUE(ballWith(50));
  EXPECT_FALSE(ballWith(50));  // the second in a row: the dim table
  EXPECT_FALSE(ballWith(70));  // between the thresholds: stays dim
  EXPECT_FALSE(ballWith(90));
  EXPECT_TRUE(ballWith(90));  // back on the normal table
  const std::string stats = h.module->statsJson();
  EXPECT_NE(stats.find("\"dim_frames\": 3"), std::string::npos) << stats;
  EXPECT_NE(stats.find("\"table_switches\": 2"), std::string::npos) << stats;
  std::uint64_t allocations = 0;
  {
    const trot::testing::AllocationCounter counter;
    for (int i = 0; i < 50; ++i) ballWith(i % 10 < 5 ? 40 : 120);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0U);
  std::filesystem::remove(dim);
}

TEST(VisionModule, ABrokenDimTableOrThresholdsWithoutAGapStopTheStart) {
  const auto broken =
      (std::filesystem::temp_directory_path() / ("trot_broken_dim_" + std::to_string(getpid()) + ".ctab")).string();
  std::ofstream(broken) << "not a colour table";
  try {
    Harness h(writeTable(), false, broken);
    ADD_FAILURE() << "a broken dim table started";
  } catch (const ColorTableError& e) {
    EXPECT_NE(std::string(e.what()).find("vision.dim_color_table"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(broken), std::string::npos) << e.what();
  }
  Harness degraded(writeTable(), true, broken);  // degraded: one table, still a ball
  degraded.run();
  EXPECT_TRUE(degraded.blackboard.get<BallPercept>().seen);
  std::filesystem::remove(broken);
  VisionParameters p;
  p.colorTablePath = writeTable();
  p.dimColorTablePath = p.colorTablePath;
  p.dimLumaBelow = 80.0F;
  p.normalLumaAbove = 80.0F;
  auto module = makeVision(p);
  Blackboard blackboard;
  EXPECT_THROW(module->start(blackboard), ConfigError);
}

TEST(VisionModule, ConfigKeysAreDeclared) {
  ConfigSchema schema;
  declareVisionConfig(schema);
  Config config(schema);
  config.applyOverride("vision.ball_diameter_mm=100");
  EXPECT_FLOAT_EQ(visionParametersFrom(config).recognition.ballDiameterMm, 100.0F);
  EXPECT_EQ(visionParametersFrom(config).colorTablePath, trot::dataPath("colortables/default.ctab"));
  EXPECT_TRUE(std::filesystem::exists(visionParametersFrom(config).colorTablePath));
}

}  // namespace
}  // namespace trot::vision
