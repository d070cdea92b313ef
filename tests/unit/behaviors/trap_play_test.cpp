// The trap in play: the shipped weights loaded at start-up, a refused file falling back to the
// hand-timed trap with the loader's file:line error, the chest PSD and trot.trap.* in the Lua
// world, and the receive skill's timing, motions and judgment.
#include "trot/behaviors/trap_play.hpp"

#include <gmock/gmock.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "lua_test_support.hpp"
#include "trot/behaviors/lua_behavior.hpp"
#include "trot/behaviors/trap_weights.hpp"
#include "trot/framework/blackboard.hpp"
#include "trot/framework/config.hpp"

namespace trot::behaviors {
namespace {

using ::testing::HasSubstr;
using testing::ScriptRun;

TrapPlaySettings shipped() {
  TrapPlaySettings s;
  s.weightsPath = learning::defaultTrapWeightsPath();
  return s;
}

// A copy of the shipped weights with one weight changed, so its checksum no longer matches.
std::string damagedWeights(const testing::ScriptDir& dir) {
  std::ifstream in(learning::defaultTrapWeightsPath());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("weights\n") + 8;
  text.replace(at, text.find('\n', at) - at, "0.5");
  return dir.write("damaged.weights", text);
}

TEST(TrapPlay, LoadsTheShippedWeightsAndDecidesLikeTheirLearner) {
  TrapPlay play(shipped());
  play.load();
  ASSERT_TRUE(play.learned()) << play.error();
  EXPECT_STREQ(play.timing(), "learned");
  learning::TrapLearner reference(learning::TileCoding{}, learning::SarsaParameters{}, 5);
  reference.loadWeights(learning::defaultTrapWeightsPath());
  int traps = 0;
  for (double x = 0.0; x <= 2000.0; x += 50.0) {
    for (double dx = -200.0; dx <= 0.0; dx += 20.0) {
      const auto a = play.decide(x, dx);
      EXPECT_EQ(a, reference.greedy({x, dx, 0.0})) << x << " " << dx;
      traps += a == learning::TrapAction::Trap ? 1 : 0;
    }
  }
  // A trained trap starts for some approaching balls and waits for others.
  EXPECT_GT(traps, 0);
  EXPECT_LT(traps, 41 * 11);
}

TEST(TrapPlay, RefusesABadFileAndFallsBackToTheHandTimedTrap) {
  testing::ScriptDir dir;
  TrapPlaySettings s;
  s.weightsPath = damagedWeights(dir);
  TrapPlay play(s);
  play.load();
  EXPECT_FALSE(play.learned());
  EXPECT_STREQ(play.timing(), "hand");
  EXPECT_THAT(play.error(), HasSubstr(s.weightsPath + ":"));
  EXPECT_THAT(play.error(), HasSubstr("checksum"));
}

TEST(TrapPlay, TheConfigKeyNamesTheFileAndEmptyIsTheShippedOne) {
  ConfigSchema schema;
  declareBehaviorConfig(schema);
  Config config(schema);
  EXPECT_EQ(luaBehaviorSettings(config, "", 1).trap.weightsPath, learning::defaultTrapWeightsPath());
  config.applyOverride("behavior.trap.weights=/elsewhere/x.weights");
  config.applyOverride("behavior.trap.timing=hand");
  const auto s = luaBehaviorSettings(config, "", 1).trap;
  EXPECT_EQ(s.weightsPath, "/elsewhere/x.weights");
  EXPECT_EQ(s.timing, "hand");
  EXPECT_THROW(config.applyOverride("behavior.trap.timing=sometimes"), std::exception);
}

TEST(TrapPlay, TheCodingKeysMustMatchTheWeightsFile) {
  testing::ScriptDir dir;
  learning::TileCoding small;
  small.memory = 64;
  small.tilings = 8;
  learning::TrapLearner trained(small, learning::SarsaParameters{}, 3);
  trained.weights()[5] = 0.25F;
  const std::string path = dir.path() + "/small.weights";
  trained.saveWeights(path);
  TrapPlaySettings s;
  s.weightsPath = path;
  TrapPlay paperCoding(s);
  paperCoding.load();
  EXPECT_FALSE(paperCoding.learned());
  EXPECT_THAT(paperCoding.error(), HasSubstr(path + ":"));
  s.memory = 64;
  s.tilings = 8;
  TrapPlay sameCoding(s);
  sameCoding.load();
  EXPECT_TRUE(sameCoding.learned()) << sameCoding.error();
}

// The module at start-up: a refused file is logged, reported in the stats, and trot.trap says
// "hand"; the good file says "learned".
class TrapModule : public ::testing::Test {
 protected:
  testing::ScriptDir dir;
  Blackboard blackboard;
  Declarations inputs;
  Declarations declared;
  std::unique_ptr<trot::Module> module;

  void start(const std::string& weights) {
    dir.write("main.lua", testing::each("trot.log(trot.trap.timing())"));
    std::filesystem::create_directories(dir.path() + "/core");
    std::filesystem::copy_file(testing::libDir() + "/core/behavior.lua", dir.path() + "/core/behavior.lua");
    inputs.writes<FrameInfo>().writes<DistanceData>();
    LuaBehaviorSettings s;
    s.folder = dir.path();
    s.root = "b";
    s.hotReload = false;
    s.trap.weightsPath = weights;
    module = makeLuaBehavior(s);
    module->declare(declared);
    declared.resolveOptionalReads(inputs.writeSet());
    inputs.createAll(blackboard);
    declared.createAll(blackboard);
    module->start(blackboard);
  }
  nlohmann::json runOnce() {
    auto& d = blackboard.get<DistanceData>();
    d.chestMm = 42.5F;
    d.chestValid = true;
    blackboard.get<FrameInfo>().time = 40'000'000;
    ModuleContext context(blackboard, declared, "LuaBehavior");
    module->run(context);
    return nlohmann::json::parse(module->statsJson());
  }
};

TEST_F(TrapModule, StartsWithTheShippedWeights) {
  start(learning::defaultTrapWeightsPath());
  const auto stats = runOnce();
  EXPECT_EQ(stats["trap_timing"], "learned");
  EXPECT_EQ(stats["trap_weights_error"], "");
  EXPECT_EQ(stats["errors"], 0) << stats.dump();
}

TEST_F(TrapModule, ABadFileLeavesTheHandTimedTrapAndSaysWhy) {
  const std::string bad = damagedWeights(dir);
  start(bad);
  const auto stats = runOnce();
  EXPECT_EQ(stats["trap_timing"], "hand");
  EXPECT_THAT(stats["trap_weights_error"].get<std::string>(), HasSubstr(bad + ":"));
  EXPECT_EQ(stats["errors"], 0) << stats.dump();
}

// The receive skill on a scripted ball rolling straight at the robot at `speed` mm/s.
struct Receiver {
  ScriptRun run;
  TrapPlay play;
  BallModel ball;
  MotionInfo motion;
  DistanceData psd;
  explicit Receiver(const TrapPlaySettings& s) : play(s) {
    play.load();
    EXPECT_TRUE(
        run.load("local r = require('skills.receive')\n"
                 "function root(w) return r.select(w) or r.receive end\n",
                 "root"))
        << run.engine->error().text();
    run.engine->setTrap(&play);
    run.world.input.ball = &ball;
    run.world.input.motion = &motion;
    run.world.input.distance = &psd;
    ball.seenThisFrame = true;
  }
  // Ticks until the skill asks for the trap; returns the ball's distance then (-1: never).
  double untilTrap(double startMm, double speedMmS) {
    const double perFrame = speedMmS / 25.0;
    ball.velocity = {static_cast<float>(-perFrame), 0.0F};
    for (double x = startMm; x > 0.0; x -= perFrame) {
      ball.position = {static_cast<float>(x), 0.0F};
      EXPECT_TRUE(run.tick()) << run.engine->error().text();
      if (std::string_view(run.requests.motion.data()) == "trap") return x;
    }
    return -1.0;
  }
  // Plays the motions out: the trap and the pre-judgment each report finished; the PSD reads `mm`.
  void finishMotions(float mm) {
    psd.chestMm = mm;
    psd.chestValid = true;
    for (const char* name : {"trap", "prejudge"}) {
      motion.kind = MotionKind::Keyframe;
      std::snprintf(motion.motion.data(), motion.motion.size(), "%s", name);
      motion.motionFinished = false;
      for (int i = 0; i < 3; ++i) ASSERT_TRUE(run.tick());
      EXPECT_STREQ(run.requests.motion.data(), name);
      motion.motionFinished = true;
      ASSERT_TRUE(run.tick());
    }
  }
};

TEST(ReceiveSkill, HandTimedTrapsWhenTheBallIsDueWithinTheCatchTime) {
  TrapPlaySettings s = shipped();
  s.timing = "hand";
  Receiver r(s);
  const double speed = 1000.0;
  const double at = r.untilTrap(1500.0, speed);
  // Due at the chest (150 mm ahead of the body centre) in under 0.2 s, and not a frame earlier.
  const double due = (at - 150.0) / speed;
  EXPECT_LT(due, s.catchTimeS);
  EXPECT_GT(due, s.catchTimeS - 0.04 - 1e-9);
}

TEST(ReceiveSkill, LearnedTrapsWhereTheLearnerSaysTrap) {
  Receiver r(shipped());
  const double speed = 1000.0;  // 40 mm per 40 ms
  const double at = r.untilTrap(1500.0, speed);
  ASSERT_GT(at, 0.0);
  // The learner's x counts from the chest, 150 mm ahead of the body centre.
  EXPECT_EQ(r.play.decide(at - 150.0, -40.0), learning::TrapAction::Trap);
  EXPECT_EQ(r.play.decide(at - 150.0 + 40.0, -40.0), learning::TrapAction::Ready);  // the decision before
}

TEST(ReceiveSkill, AHeldBallIsShotAndAMissedOneIsNot) {
  for (const float mm : {45.0F, 250.0F}) {
    TrapPlaySettings s = shipped();
    s.timing = "hand";
    Receiver r(s);
    ASSERT_GT(r.untilTrap(1000.0, 1000.0), 0.0);
    r.finishMotions(mm);
    ASSERT_TRUE(r.run.tick());
    const bool held = mm <= s.heldMm;
    // Held: the turn towards the goal walks; missed: the robot waits to face a new ball.
    EXPECT_EQ(r.run.engine->running().find("afterTrap") != std::string::npos, held) << r.run.engine->running();
  }
}

TEST(TrapWorld, TheChestPsdIsInTheWorld) {
  ScriptRun run;
  DistanceData psd;
  psd.chestMm = 57.5F;
  psd.chestValid = true;
  psd.headMm = 800.0F;
  run.world.input.distance = &psd;
  ASSERT_TRUE(
      run.load(testing::each("print(world.psd.chestMm, world.psd.chestValid, world.psd.headMm, world.psd.headValid)")));
  for (int i = 0; i < 2; ++i) ASSERT_TRUE(run.tick()) << run.engine->error().text();
  ASSERT_EQ(run.requests.output.size(), 1U);
  EXPECT_EQ(run.requests.output[0].view(), "57.5\ttrue\t800.0\tfalse");
}

TEST(ReceiveSkill, WithoutWeightsDecideIsNilAndTheTimingHand) {
  ScriptRun run;
  ASSERT_TRUE(run.load(testing::each("print(trot.trap.decide(100, -50), trot.trap.timing(), trot.trap.inPlay())")));
  for (int i = 0; i < 2; ++i) ASSERT_TRUE(run.tick()) << run.engine->error().text();
  ASSERT_EQ(run.requests.output.size(), 1U);
  EXPECT_EQ(run.requests.output[0].view(), "nil\thand\tfalse");
}

}  // namespace
}  // namespace trot::behaviors
