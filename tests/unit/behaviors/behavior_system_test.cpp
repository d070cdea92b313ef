// The behaviour system's semantics (Jolly Pochie ch. 5) through the real runtime.
#include <gmock/gmock.h>

#include "lua_test_support.hpp"

namespace trot::behaviors {
namespace {

using ::testing::ElementsAre;
using testing::ScriptDir;
using testing::TickWorld;

class BehaviorSystem : public ::testing::Test {
 protected:
  Rng rng{7};
  LuaEngine engine{EngineLimits{}, &rng};
  ScriptDir dir;
  TickWorld world;
  Requests requests;

  void load(const std::string& script, const std::string& root) {
    dir.write("main.lua", script);
    engine.setRecordCalls(true);
    ASSERT_TRUE(engine.load(dir.spec("main.lua", root))) << engine.error().text();
  }
  std::vector<std::string> tick() {
    EXPECT_TRUE(engine.tick(world.next(), requests)) << engine.error().text();
    return engine.calls();
  }
};

TEST_F(BehaviorSystem, ReportExamplePrintsOnceAndCallsInitActionFinish) {
  load(R"(
foo = Behavior("foo")
function foo.init() foo.setState("action01") end
function foo.action01() print("action01"); foo.setState("finish") end
function foo.finish() end
)", "foo");
  std::vector<std::string> all;
  int printed = 0;
  for (int i = 0; i < 5; ++i) {
    for (const auto& c : tick()) all.push_back(c);
    for (const auto& line : requests.output) printed += line.view() == "action01" ? 1 : 0;
  }
  EXPECT_THAT(all, ElementsAre("init", "action01", "finish", "finish", "finish"));
  EXPECT_EQ(printed, 1);
  EXPECT_EQ(engine.state(), "finish");
}

// A strategy that asks for `normal` from tick 3 on while `stubborn` (non-stop) runs three states.
constexpr const char* kExchange = R"(
stubborn = NonstopBehavior("stubborn")
function stubborn.init() stubborn.setState("a") end
function stubborn.a() stubborn.setState("b") end
function stubborn.b() stubborn.setState("finish") end
soft = Behavior("soft")
function soft.init() soft.setState("walk") end
function soft.walk() end
normal = Behavior("normal")
function normal.init() normal.setState("run") end
function normal.run() end
local n = 0
function strategy()
  n = n + 1
  if n < 3 then return FIRST end
  return normal
end
)";

TEST_F(BehaviorSystem, NonstopRunsUntilItTerminates) {
  load(std::string("FIRST = nil\n") + kExchange + "FIRST = stubborn\n", "strategy");
  EXPECT_THAT(tick(), ElementsAre("init"));
  EXPECT_THAT(tick(), ElementsAre("a"));
  EXPECT_THAT(tick(), ElementsAre("b"));       // normal is asked for, but stubborn has not finished
  EXPECT_THAT(tick(), ElementsAre("init"));    // finished now: exchanged
  EXPECT_EQ(engine.running(), "normal");
}

TEST_F(BehaviorSystem, NormalIsExchangedAtAnyCycle) {
  load(std::string("FIRST = nil\n") + kExchange + "FIRST = soft\n", "strategy");
  EXPECT_THAT(tick(), ElementsAre("init"));
  EXPECT_THAT(tick(), ElementsAre("walk"));
  EXPECT_THAT(tick(), ElementsAre("init"));
  EXPECT_EQ(engine.running(), "normal");
}

TEST_F(BehaviorSystem, ComboRunsPartsInOrderAndNests) {
  load(R"(
local function two(name)
  local b = Behavior(name)
  b.init = function() b.setState("go") end
  b.go = function() b.setState("finish") end
  return b
end
a, b, c = two("a"), two("b"), two("c")
inner = ComboBehavior("inner", a, b)
outer = ComboBehavior("outer", inner, c)
)", "outer");
  std::vector<std::string> all;
  for (int i = 0; i < 8; ++i)
    for (const auto& call : tick()) all.push_back(call);
  EXPECT_THAT(all, ElementsAre("outer.inner.a.init", "outer.inner.a.go", "outer.inner.b.init", "outer.inner.b.go",
                               "outer.c.init", "outer.c.go", "outer.c.finish", "outer.c.finish"));
  EXPECT_EQ(engine.running(), "outer/c");
}

TEST_F(BehaviorSystem, ComboExchangeFollowsTheRunningPart) {
  load(R"(
catch = NonstopBehavior("catch")
function catch.init() catch.setState("hold") end
function catch.hold() catch.setState("finish") end
turn = Behavior("turn")
function turn.init() turn.setState("turning") end
function turn.turning() end
shootAfterCatch = ComboBehavior("shootAfterCatch", catch, turn)
other = Behavior("other")
function other.init() other.setState("x") end
function other.x() end
local n = 0
function strategy() n = n + 1; if n == 1 then return shootAfterCatch end return other end
)", "strategy");
  EXPECT_THAT(tick(), ElementsAre("shootAfterCatch.catch.init"));
  EXPECT_THAT(tick(), ElementsAre("shootAfterCatch.catch.hold"));  // non-stop part holds the combo
  EXPECT_THAT(tick(), ElementsAre("init"));  // catch terminated, turn (normal) is next: exchangeable
  EXPECT_EQ(engine.running(), "other");
}

TEST_F(BehaviorSystem, StrategyChoosingAFinishedBehaviourAgainRestartsIt) {
  load(R"(
kick = NonstopBehavior("kick")
function kick.init() kick.setState("finish") end
function strategy() return "kick" end
)", "strategy");
  EXPECT_THAT(tick(), ElementsAre("init"));
  EXPECT_THAT(tick(), ElementsAre("init"));
}

TEST_F(BehaviorSystem, TimeInStateCountsFromTheStateChange) {
  load(R"(
b = Behavior("b")
function b.init() b.setState("wait") end
function b.wait() print(string.format("%.2f", b.timeInState())) end
)", "b");
  tick();
  tick();
  ASSERT_EQ(requests.output.size(), 1U);
  EXPECT_EQ(requests.output[0].view(), "0.04");
  tick();
  EXPECT_EQ(requests.output[0].view(), "0.08");
}

struct ErrorCase {
  const char* name;
  const char* script;
  const char* root;
  bool failsAtLoad;
  const char* message;
  int line;
};

class BehaviorErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(BehaviorErrors, NamesTheProblemWithFileAndLine) {
  const ErrorCase& c = GetParam();
  Rng rng(1);
  LuaEngine engine(EngineLimits{}, &rng);
  ScriptDir dir;
  const std::string path = dir.write("main.lua", c.script);
  const bool loaded = engine.load(dir.spec("main.lua", c.root));
  ScriptError error = engine.error();
  if (loaded) {
    ASSERT_FALSE(c.failsAtLoad) << "loaded although it should not";
    TickWorld world;
    Requests requests;
    bool failed = false;
    for (int i = 0; i < 3 && !failed; ++i) failed = !engine.tick(world.next(), requests);
    ASSERT_TRUE(failed);
    error = engine.error();
  } else {
    ASSERT_TRUE(c.failsAtLoad) << error.text();
  }
  EXPECT_THAT(error.message, ::testing::HasSubstr(c.message));
  EXPECT_EQ(error.file, path);
  EXPECT_EQ(error.line, c.line) << error.text();
  EXPECT_THAT(error.traceback, ::testing::HasSubstr("stack traceback"));
}

INSTANTIATE_TEST_SUITE_P(
    All, BehaviorErrors,
    ::testing::Values(
        ErrorCase{"unknown_state", "b = Behavior('b')\nfunction b.init()\n  b.setState('nowhere')\nend\n", "b", false,
                  "unknown state 'nowhere'", 3},
        ErrorCase{"no_state_after_init", "b = Behavior('b')\nfunction b.init() end\n", "b", false,
                  "init did not call setState", 1},
        ErrorCase{"state_function_removed", "b = Behavior('b')\nfunction b.init() b.setState('x') end\nfunction b.x() b.x = nil end\n",
                  "b", false, "is in state 'x', which has no function b.x", 1},
        ErrorCase{"no_init", "b = Behavior('b')\n", "b", false, "is in state 'init', which has no function", 1},
        ErrorCase{"duplicate", "a = Behavior('same')\n\nb = Behavior('same')\n", "a", true, "two behaviours named 'same'", 3},
        ErrorCase{"combo_before_defined", "a = Behavior('a')\nc = ComboBehavior(a, later)\n", "c", true,
                  "'later' is used before it is defined", 2},
        ErrorCase{"combo_nil_part", "a = Behavior('a')\nlocal x\nc = ComboBehavior(a, x)\n", "c", true,
                  "part 2 is nil, not a behaviour", 3},
        ErrorCase{"strategy_unknown_name", "function s()\n  return 'ghost'\nend\n", "s", false, "unknown behaviour 'ghost'", 0},
        ErrorCase{"root_missing", "x = 1\n", "nothing", true, "root 'nothing' is neither", 0}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace trot::behaviors
