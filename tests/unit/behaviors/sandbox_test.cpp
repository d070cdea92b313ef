// Sandbox, budgets, memory cap, read-only world, seeded random numbers.
#include <gmock/gmock.h>

#include <cstdio>

#include "lua_test_support.hpp"

namespace trot::behaviors {
namespace {

using ::testing::HasSubstr;
using testing::each;
using testing::ScriptRun;

TEST(Sandbox, DangerousLibrariesAreAbsent) {
  ScriptRun r;
  ASSERT_TRUE(r.load(each(R"(
for _, name in ipairs({'os', 'io', 'load', 'loadstring', 'dofile', 'loadfile', 'debug', 'package',
                       'collectgarbage', 'coroutine', 'rawset'}) do
  if rawget(_G, name) ~= nil then error('present: ' .. name) end
end
if string.dump ~= nil then error('string.dump present') end
print('clean')
)"))) << r.engine->error().text();
  ASSERT_TRUE(r.tick());
  ASSERT_TRUE(r.tick()) << r.engine->error().text();
  EXPECT_EQ(r.requests.output[0].view(), "clean");
}

// A finalizer would run in the collector's step or in lua_close, outside the tick budget: a
// looping one would hang the loop. setmetatable refuses it, and plain metatables still work.
TEST(Sandbox, FinalizersAreRefused) {
  ScriptRun r;
  ASSERT_TRUE(r.load(each(R"(
local plain = setmetatable({}, {__index = function() return 7 end})
print(plain.anything)
setmetatable({}, {__gc = function() while true do end end})
)"))) << r.engine->error().text();
  ASSERT_TRUE(r.tick()) << r.engine->error().text();  // init
  EXPECT_FALSE(r.tick());
  EXPECT_THAT(r.engine->error().message, HasSubstr("__gc finalizers are not allowed"));
  EXPECT_EQ(r.requests.output[0].view(), "7");
  // Adding __gc after the metatable is set marks nothing: the collector and close return.
  ScriptRun late;
  ASSERT_TRUE(late.load(each(R"(
local mt = {}
setmetatable({}, mt)
mt.__gc = function() while true do end end
)"))) << late.engine->error().text();
  EXPECT_TRUE(late.tick()) << late.engine->error().text();
  EXPECT_TRUE(late.tick()) << late.engine->error().text();
  late.engine->collectGarbage();
  late.engine->close();
}

TEST(Sandbox, RequireStaysInsideTheFolder) {
  ScriptRun r;
  r.dir.write("skills/helper.lua", "return { answer = 42 }\n");
  ASSERT_TRUE(r.load(each("print(require('skills.helper').answer)"))) << r.engine->error().text();
  r.tick();
  ASSERT_TRUE(r.tick()) << r.engine->error().text();
  EXPECT_EQ(r.requests.output[0].view(), "42");
  for (const char* bad : {"'../etc/passwd'", "'/etc/passwd'", "'..secret'", "'a..b'"}) {
    ScriptRun q;
    EXPECT_FALSE(q.load("require(" + std::string(bad) + ")\n")) << bad;
    EXPECT_THAT(q.engine->error().message, HasSubstr("dotted identifiers inside the behaviour folder")) << bad;
  }
  ScriptRun missing;
  EXPECT_FALSE(missing.load("require('nothere')\n"));
  EXPECT_THAT(missing.engine->error().message, HasSubstr("module 'nothere' not found"));
  EXPECT_EQ(missing.engine->error().line, 1);
}

TEST(Budget, AnEndlessLoopIsAbortedAndTheNextTickResumes) {
  ScriptRun r;
  r.limits.tickInstructions = 100000;
  // This test is about the instruction budget: keep the wall-clock backstop out of the way, or a
  // slow machine (qemu, a loaded CI box) trips it first.
  r.limits.tickWallUs = 60'000'000;
  ASSERT_TRUE(r.load(each(R"(
memory.n = (memory.n or 0) + 1
if memory.n == 2 then
  while true do end
end
print('tick ' .. memory.n)
)"))) << r.engine->error().text();
  ASSERT_TRUE(r.tick());
  ASSERT_TRUE(r.tick());
  EXPECT_FALSE(r.tick());
  EXPECT_TRUE(r.engine->error().budget);
  EXPECT_THAT(r.engine->error().message, HasSubstr("over the instruction budget"));
  EXPECT_EQ(r.engine->error().line, 7) << r.engine->error().text();  // the while loop
  ASSERT_TRUE(r.tick()) << r.engine->error().text();
  EXPECT_EQ(r.requests.output[0].view(), "tick 3");
}

TEST(Budget, PcallCannotCatchTheAbort) {
  ScriptRun r;
  r.limits.tickInstructions = 100000;
  ASSERT_TRUE(r.load(each(R"(
for _ = 1, 100 do
  local ok = pcall(function() while true do end end)
  if not ok then print('caught') end
end
print('escaped')
)")));
  r.tick();
  EXPECT_FALSE(r.tick());
  EXPECT_TRUE(r.engine->error().budget);
  EXPECT_TRUE(r.requests.output.empty() || r.requests.output[0].view() != "escaped");
}

TEST(Budget, TheWallClockBacksTheCountUp) {
  ScriptRun r;
  r.limits.tickInstructions = 1'000'000'000'000ULL;
  r.limits.tickWallUs = 2000;
  // The instruction budget is out of reach here: only the cost clock stops the loop.
  ASSERT_TRUE(r.load(each("for _ = 1, 1e9 do local _ = string.rep('x', 1000) end")));
  r.tick();
  EXPECT_FALSE(r.tick());
  EXPECT_TRUE(r.engine->error().budget);
  EXPECT_THAT(r.engine->error().message, HasSubstr("wall-clock"));
}

TEST(Budget, MemoryCapTurnsIntoAnError) {
  ScriptRun r;
  r.limits.memoryBytes = 1024 * 1024;
  r.limits.tickWallUs = 10'000'000;  // the cap, not the clock, must stop it
  r.limits.tickInstructions = 1'000'000'000;
  ASSERT_TRUE(r.load(each("local t = {}\nfor i = 1, 1e7 do t[i] = string.rep('y', 64) .. i end")));
  r.tick();
  EXPECT_FALSE(r.tick());
  EXPECT_TRUE(r.engine->error().memory);
  EXPECT_LE(r.engine->heap().peak(), 1024U * 1024U);
  EXPECT_THAT(r.engine->error().file, HasSubstr("main.lua")) << r.engine->error().text();
}

// The collector runs between ticks (collectStep), not inside them: garbage piles up while only
// ticks run, and the steps keep the heap near its live size.
TEST(Collector, RunsBetweenTicksAndKeepsTheHeapBounded) {
  const std::string garbage = each("local t = {}\nfor i = 1, 200 do t[i] = {i, tostring(i)} end");
  // The wall-clock backstop is lifted: a tick preempted on a loaded test machine must not abort.
  ScriptRun stepped;
  stepped.limits.tickWallUs = 10'000'000;
  ASSERT_TRUE(stepped.load(garbage)) << stepped.engine->error().text();
  ScriptRun unstepped;
  unstepped.limits.tickWallUs = 10'000'000;
  ASSERT_TRUE(unstepped.load(garbage)) << unstepped.engine->error().text();
  for (int i = 0; i < 300; ++i) {
    ASSERT_TRUE(stepped.tick()) << stepped.engine->error().text();
    stepped.engine->collectStep();
    ASSERT_TRUE(unstepped.tick()) << unstepped.engine->error().text();
  }
  std::printf("heap after 300 ticks: %zu KiB with the steps, %zu KiB without\n",
              stepped.engine->heap().used() / 1024, unstepped.engine->heap().used() / 1024);
  EXPECT_LT(stepped.engine->heap().used(), 512U * 1024U);
  EXPECT_GT(unstepped.engine->heap().used(), 3U * stepped.engine->heap().used());
}

TEST(World, IsReadOnly) {
  ScriptRun r;
  ASSERT_TRUE(r.load(each("world.ball.x = 5")));
  r.tick();
  EXPECT_FALSE(r.tick());
  EXPECT_THAT(r.engine->error().message, HasSubstr("world is read-only"));
  EXPECT_EQ(r.engine->error().line, 4);
}

TEST(World, ShowsTheRepresentations) {
  ScriptRun r;
  BallModel ball;
  ball.seenThisFrame = true;
  ball.position = {300.0F, 400.0F};
  ball.fieldPosition = {1000.0F, -200.0F};
  TeammateStates mates;
  mates.mates.push_back(Teammate{});
  mates.mates[0].player = 3;
  mates.mates[0].pose.x = -1500.0F;
  GameState game;
  game.state = GamePhaseState::Playing;
  game.theirScore = 2;
  r.world.input.ball = &ball;
  r.world.input.mates = &mates;
  r.world.input.game = &game;
  ASSERT_TRUE(r.load(each(R"(
print(world.ball.seen, world.ball.distance, world.ball.fieldX, #world.teammates,
      world.teammates[1].player, world.teammates[1].x, world.teammates[2], world.game.state,
      world.game.theirScore, #world.opponents)
)")));
  r.tick();
  ASSERT_TRUE(r.tick()) << r.engine->error().text();
  EXPECT_EQ(r.requests.output[0].view(), "true\t500.0\t1000.0\t1\t3\t-1500.0\tnil\tplaying\t2\t0");
}

TEST(Random, ComesFromTheSeededRng) {
  auto draw = [](std::uint64_t seed) {
    ScriptRun r;
    r.rng = Rng(seed);
    EXPECT_TRUE(r.load(each("print(math.random(1, 1000000), math.random())")));
    r.tick();
    r.tick();
    return std::string(r.requests.output[0].view());
  };
  EXPECT_EQ(draw(5), draw(5));
  EXPECT_NE(draw(5), draw(6));
  ScriptRun r;
  ASSERT_TRUE(r.load(each("math.randomseed(1)")));
  r.tick();
  EXPECT_FALSE(r.tick());
}

TEST(Requests, ReachTheHost) {
  ScriptRun r;
  ASSERT_TRUE(r.load(each(R"(
trot.walk(100, -50, 0.5)
trot.headScan(2)
trot.team{role = 'attacker', chasing = true, modifiedBallDistance = 812}
trot.led(3, 1, 0.5, 0)
trot.log('hello', 1)
)")));
  r.tick();
  ASSERT_TRUE(r.tick()) << r.engine->error().text();
  EXPECT_EQ(r.requests.kind, MotionKind::Walk);
  EXPECT_FLOAT_EQ(r.requests.walk.x, 100.0F);
  EXPECT_FLOAT_EQ(r.requests.walk.y, -50.0F);
  EXPECT_EQ(r.requests.head.mode, HeadMode::Scan);
  EXPECT_EQ(r.requests.head.scanPattern, 2);
  EXPECT_EQ(r.requests.team.role, PlayerRole::Attacker);
  EXPECT_TRUE(r.requests.team.chasing);
  EXPECT_FLOAT_EQ(r.requests.team.modifiedBallDistanceMm, 812.0F);
  EXPECT_TRUE(r.requests.ledSet.test(2));
  EXPECT_FLOAT_EQ(r.requests.leds.leds[2].g, 0.5F);
  ASSERT_EQ(r.requests.logs.size(), 1U);
  EXPECT_EQ(r.requests.logs[0].view(), "hello\t1");
  ScriptRun bad;
  ASSERT_TRUE(bad.load(each("trot.team{colour = 'red'}")));
  bad.tick();
  EXPECT_FALSE(bad.tick());
  EXPECT_THAT(bad.engine->error().message, HasSubstr("unknown field 'colour'"));
}

}  // namespace
}  // namespace trot::behaviors
