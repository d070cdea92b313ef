// Hot reload: carry-over between engines, and the LuaBehavior module's inotify-driven swap,
// rejection of bad code, safe behaviour and stats.
#include <gmock/gmock.h>

#include <nlohmann/json.hpp>

#include "lua_test_support.hpp"
#include "trot/behaviors/lua_behavior.hpp"
#include "trot/framework/blackboard.hpp"

namespace trot::behaviors {
namespace {

using ::testing::HasSubstr;
using testing::ScriptDir;
using testing::TickWorld;

constexpr const char* kCounter = R"(
counter = Behavior("counter")
function counter.init() counter.setState("one") end
function counter.one() memory.ticks = (memory.ticks or 0) + 1; counter.setState("two") end
function counter.two() memory.ticks = memory.ticks + 1; print(VERSION .. " " .. memory.ticks) end
)";

TEST(Carry, NewCodeKeepsBehaviourStateTimeAndMemory) {
  ScriptDir dir;
  Rng rng(1);
  TickWorld world;
  Requests requests;
  LuaEngine old(EngineLimits{}, &rng);
  old.setRecordCalls(true);
  dir.write("main.lua", std::string("VERSION = 'v1'\n") + kCounter);
  ASSERT_TRUE(old.load(dir.spec("main.lua", "counter")));
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(old.tick(world.next(), requests));
  EXPECT_EQ(requests.output[0].view(), "v1 2");

  dir.write("main.lua", std::string("VERSION = 'v2'\n") + kCounter);
  LuaEngine fresh(EngineLimits{}, &rng);
  fresh.setRecordCalls(true);
  ASSERT_TRUE(fresh.load(dir.spec("main.lua", "counter"), &old)) << fresh.error().text();
  ASSERT_TRUE(fresh.tick(world.next(), requests)) << fresh.error().text();
  EXPECT_THAT(fresh.calls(), ::testing::ElementsAre("two"));  // no init: the state carried over
  EXPECT_EQ(requests.output[0].view(), "v2 3");
}

// Drives the module on its own blackboard, as the cognition loop would.
class Module : public ::testing::Test {
 protected:
  ScriptDir dir;
  Blackboard blackboard;
  Declarations inputs;
  Declarations declared;
  std::unique_ptr<trot::Module> module;
  std::uint64_t cycle = 0;

  void start(const std::string& script, int tickWallUs = 5000) {
    dir.write("main.lua", script);
    inputs.writes<FrameInfo>().writes<MotionInfo>().writes<RobotIdentity>();
    LuaBehaviorSettings s;
    s.folder = dir.path();
    s.root = "b";
    s.limits.tickInstructions = 200000;
    s.limits.tickWallUs = tickWallUs;
    // The core comes from the shipped folder.
    module = makeLuaBehavior(s);
    module->declare(declared);
    declared.resolveOptionalReads(inputs.writeSet());
    inputs.createAll(blackboard);
    declared.createAll(blackboard);
    std::filesystem::create_directories(dir.path() + "/core");
    std::filesystem::copy_file(testing::libDir() + "/core/behavior.lua", dir.path() + "/core/behavior.lua",
                               std::filesystem::copy_options::overwrite_existing);
    module->start(blackboard);
  }
  void run() {
    auto& frame = blackboard.get<FrameInfo>();
    frame.cycle = ++cycle;
    frame.time = static_cast<hal::TimeNs>(cycle) * 40'000'000;
    ModuleContext context(blackboard, declared, "LuaBehavior");
    module->run(context);
  }
  nlohmann::json stats() const { return nlohmann::json::parse(module->statsJson()); }
  const MotionRequest& motion() { return blackboard.get<MotionRequest>(); }
};

std::string walker(const std::string& speed) {
  return "b = Behavior('b')\nfunction b.init() b.setState('go') end\nfunction b.go()\n  trot.walk(" + speed + ")\nend\n";
}

TEST_F(Module, SwapsInEditedCodeWithinOneCycle) {
  start(walker("100"));
  run();
  run();
  EXPECT_FLOAT_EQ(motion().walk.x, 100.0F);
  dir.write("main.lua", walker("200"));
  run();  // the change is picked up in the very next cycle
  EXPECT_FLOAT_EQ(motion().walk.x, 200.0F);
  EXPECT_EQ(stats()["reloads"], 1);
  EXPECT_GT(stats()["reload_us_last"].get<double>(), 0.0);
}

TEST_F(Module, ModulesInNewSubfoldersAreWatched) {
  start(walker("100"));
  run();
  run();
  std::filesystem::create_directories(dir.path() + "/fresh");
  run();  // the new folder itself
  dir.write("main.lua", "local speed = require('fresh.speed')\n" + walker("speed"));
  dir.write("fresh/speed.lua", "return 150\n");
  run();
  EXPECT_FLOAT_EQ(motion().walk.x, 150.0F);
  dir.write("fresh/speed.lua", "return 175\n");  // only the module in the new folder changes
  run();
  EXPECT_FLOAT_EQ(motion().walk.x, 175.0F);
}

TEST_F(Module, ABadEditChangesNothingButTheErrorReport) {
  start(walker("100"));
  run();
  run();
  dir.write("main.lua", "b = Behavior('b'\n");  // syntax error
  run();
  EXPECT_FLOAT_EQ(motion().walk.x, 100.0F);
  EXPECT_EQ(stats()["reload_failures"], 1);
  EXPECT_THAT(stats()["last_error"].get<std::string>(), HasSubstr("main.lua:2:"));
  dir.write("main.lua", walker("100") + "b.go = function() error('smoke') end\n");  // fails its smoke tick
  run();
  EXPECT_FLOAT_EQ(motion().walk.x, 100.0F);
  EXPECT_EQ(stats()["reload_failures"], 2);
  EXPECT_THAT(stats()["last_error"].get<std::string>(), HasSubstr("smoke"));
  dir.write("main.lua", walker("100") + "b.go = function() while true do end end\n");  // over budget
  run();
  EXPECT_EQ(stats()["reload_failures"], 3);
  EXPECT_EQ(stats()["budget_aborts"], 1);
  EXPECT_FLOAT_EQ(motion().walk.x, 100.0F);
}

TEST_F(Module, FailingTicksGiveTheSafeBehaviourAndGoodTicksResume) {
  start(R"(
b = Behavior('b')
function b.init() b.setState('go') end
function b.go()
  memory.n = (memory.n or 0) + 1
  if memory.n == 2 then error('boom') end
  if memory.n == 3 then while true do end end
  trot.walk(150)
end
)");
  run();
  run();  // n = 1
  EXPECT_EQ(motion().kind, MotionKind::Walk);
  run();  // n = 2: error
  EXPECT_EQ(motion().kind, MotionKind::Stand);
  EXPECT_EQ(motion().head.mode, HeadMode::Scan);
  EXPECT_TRUE(blackboard.get<BehaviorStatus>().safeMode);
  run();  // n = 3: over budget
  EXPECT_EQ(motion().kind, MotionKind::Stand);
  run();  // n = 4: fine again
  EXPECT_EQ(motion().kind, MotionKind::Walk);
  EXPECT_FALSE(blackboard.get<BehaviorStatus>().safeMode);
  const auto s = stats();
  EXPECT_EQ(s["errors"], 2);
  EXPECT_EQ(s["budget_aborts"], 1);
  EXPECT_EQ(s["last_error_line"], 7);
  EXPECT_THAT(s["last_error"].get<std::string>(), HasSubstr("stack traceback"));
  for (const char* key : {"reloads", "reload_failures", "tick_us_p50", "tick_us_p99"}) EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(std::string(blackboard.get<BehaviorStatus>().behavior.data()), "b");
}

}  // namespace
}  // namespace trot::behaviors
