// A behaviour script as a hostile team-mate would write it: each attack must end its tick within
// the budget with an error that names file:line, leave the engine able to run the next tick, and
// leave the process's memory where it was.
#include <gmock/gmock.h>
#include <malloc.h>

#include <chrono>
#include <ctime>

#include "lua_test_support.hpp"

namespace trot::behaviors {
namespace {

using testing::each;
using ::testing::HasSubstr;
using testing::ScriptDir;
using testing::ScriptRun;
using testing::TickWorld;

double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

// The tick's budgets for these tests: the wall clock is what must stop the C loops, so it is
// short; the CPU time a tick takes is asserted (not its wall time, which preemption on a loaded
// machine stretches).
constexpr std::int64_t kWallUs = 10'000;
constexpr double kCpuBoundMs = 40.0;

struct Attack {
  ScriptRun run;
  double cpuMs = 0.0;
  // `prelude` lines come before the behaviour, whose body starts at line 4 + their count.
  explicit Attack(const std::string& body, const std::string& prelude = "", std::int64_t wallUs = kWallUs) {
    run.limits.tickWallUs = wallUs;
    EXPECT_TRUE(run.load(prelude + each(body))) << run.engine->error().text();
    EXPECT_TRUE(run.tick()) << run.engine->error().text();  // init
  }
  bool tick() {
    const double t0 = threadCpuMs();
    const bool ok = run.tick();
    cpuMs = threadCpuMs() - t0;
    return ok;
  }
  const ScriptError& error() const { return run.engine->error(); }
  // The attack's tick failed in time, naming the line, and the engine still runs a tick.
  void expectAbortedAt(int line) {
    EXPECT_FALSE(tick());
    EXPECT_LT(cpuMs, kCpuBoundMs);
    EXPECT_TRUE(error().budget) << error().text();
    EXPECT_EQ(error().line, line) << error().text();
    EXPECT_THAT(error().file, HasSubstr("main.lua"));
  }
};

TEST(Hostile, ACloseHandlerThatLoopsWhileAnErrorUnwindsIsAborted) {
  Attack a(R"(local x <close> = setmetatable({}, {__close = function()
  while true do end
end})
error("boom"))");
  a.expectAbortedAt(5);
  EXPECT_THAT(a.error().message, HasSubstr("over the"));
}

TEST(Hostile, AnErrorObjectWhoseTostringLoopsIsAborted) {
  Attack a(R"(error(setmetatable({}, {__tostring = function()
  while true do end
end})))");
  a.expectAbortedAt(5);
}

TEST(Hostile, StringRepOfAnEmptyPieceEndsAndAHugeResultIsRefused) {
  Attack a("print(#string.rep('', 1e17), #string.rep('', 1e17, ''))");
  EXPECT_TRUE(a.tick()) << a.error().text();
  EXPECT_LT(a.cpuMs, kCpuBoundMs);
  ASSERT_FALSE(a.run.requests.output.empty());
  EXPECT_EQ(a.run.requests.output[0].view(), "0\t0");
  Attack huge("local s = ('x'):rep(1e17)");
  EXPECT_FALSE(huge.tick());
  EXPECT_THAT(huge.error().message, HasSubstr("main.lua:4: string.rep: a result of"));
}

TEST(Hostile, TableMoveOverAHugeRangeIsAborted) {
  Attack a("table.move({}, 1, 1e17, 2)");
  a.expectAbortedAt(4);
  EXPECT_THAT(a.error().message, HasSubstr("in a library function"));
}

TEST(Hostile, InsertAndRemoveBehindAHugeLengthAreAborted) {
  Attack insert("table.insert(setmetatable({}, {__len = function() return 1e15 end}), 1, 0)");
  insert.expectAbortedAt(4);
  Attack remove("table.remove(setmetatable({}, {__len = function() return 1e15 end}), 1)");
  remove.expectAbortedAt(4);
}

TEST(Hostile, ABacktrackingPatternIsRefusedAndOrdinaryOnesWork) {
  Attack a(R"(local s = string.rep("a", 3000)
local k, v = string.match('x=12', '(%w+)=(%d+)')
local g, c = ('a,b,c'):gsub(',', ';')
print(k, v, g, c, s:find('aab', 1, true))
string.find(s, string.rep('a-', 20) .. 'b'))");
  EXPECT_FALSE(a.tick());
  EXPECT_LT(a.cpuMs, kCpuBoundMs);
  ASSERT_FALSE(a.run.requests.output.empty());
  EXPECT_EQ(a.run.requests.output[0].view(), "x\t12\ta;b;c\t2\tnil");
  EXPECT_EQ(a.error().line, 8) << a.error().text();
  EXPECT_THAT(a.error().message, HasSubstr("may backtrack"));
}

// 100,000 strings sorted in C took 90 ms a tick, never counted as an overrun.
TEST(Hostile, ASortTooBigForATickIsAbortedAndSmallerSortsAreRight) {
  Attack a("table.sort(BIG)", "BIG = {}\nfor i = 1, 100000 do BIG[i] = tostring(i * 7919 % 100003) end\n");
  for (int i = 0; i < 3; ++i) a.expectAbortedAt(6);
  // Heap sort past 1024 entries without a comparator, Lua's own sort with a Lua comparator.
  Attack small(R"(local t, u = {}, {}
for i = 1, 5000 do t[i] = (i * 7919) % 5003; u[i] = tostring(t[i]) end
table.sort(t); table.sort(u)
local asc, text = true, true
for i = 2, #t do asc = asc and t[i - 1] < t[i]; text = text and u[i - 1] < u[i] end
table.sort(t, function(x, y) return x > y end)
print(asc, text, #t, t[1], t[#t]))",
               "", 10'000'000);
  EXPECT_TRUE(small.tick()) << small.error().text();
  ASSERT_FALSE(small.run.requests.output.empty());
  EXPECT_EQ(small.run.requests.output[0].view(), "true\ttrue\t5000\t5002\t1");
}

TEST(Hostile, AHugeLineNumberInAnErrorMessageIsNoCrash) {
  Attack a(R"(error("x:99999999999: boom", 0))");
  EXPECT_FALSE(a.tick());
  EXPECT_THAT(a.error().message, HasSubstr("x:99999999999: boom"));
  EXPECT_THAT(a.error().file, HasSubstr("main.lua"));
}

TEST(Hostile, AHugeErrorMessageIsCut) {
  Attack a("error(string.rep('m', 1000000))");
  EXPECT_FALSE(a.tick());
  EXPECT_LT(a.error().message.size(), 1200U);
  EXPECT_LT(a.error().text().size(), 6000U);
  EXPECT_THAT(a.error().message, HasSubstr("bytes in all"));
}

TEST(Hostile, OutOfMemoryNamesTheScriptLine) {
  ScriptRun r;
  r.limits.memoryBytes = 1024 * 1024;
  r.limits.tickWallUs = 10'000'000;
  r.limits.tickInstructions = 1'000'000'000;
  ASSERT_TRUE(r.load(each("local t = {}\nfor i = 1, 1e7 do\n  t[#t + 1] = 'y' .. i\nend")));
  ASSERT_TRUE(r.tick());
  EXPECT_FALSE(r.tick());
  EXPECT_TRUE(r.engine->error().memory);
  EXPECT_THAT(r.engine->error().message, HasSubstr("out of Lua memory"));
  EXPECT_THAT(r.engine->error().file, HasSubstr("main.lua"));
  EXPECT_GE(r.engine->error().line, 5) << r.engine->error().text();
  EXPECT_LE(r.engine->error().line, 6) << r.engine->error().text();
  EXPECT_LE(r.engine->heap().peak(), 1024U * 1024U);
}

TEST(Hostile, WorldIsReadOnlyThroughPairs) {
  Attack a(R"(local n = 0
for k, v in pairs(world) do n = n + 1 end
local _, state = pairs(world)
print(n > 0, rawequal(state, world))
state.ball = 5)");
  EXPECT_FALSE(a.tick());
  ASSERT_FALSE(a.run.requests.output.empty());
  EXPECT_EQ(a.run.requests.output[0].view(), "true\ttrue");
  EXPECT_THAT(a.error().message, HasSubstr("world is read-only"));
  EXPECT_EQ(a.error().line, 8);
}

// Each failed require left its std::strings on the C++ heap (about 156 bytes a call).
TEST(Hostile, AFailingRequireLeaksNothing) {
  Attack a("for _ = 1, 20 do pcall(require, 'no.such.module') end");
  auto ticks = [&a](int n) {
    for (int i = 0; i < n; ++i) {
      ASSERT_TRUE(a.tick()) << a.error().text();
      a.run.engine->collectStep();
    }
  };
  ticks(50);
  const std::size_t before = mallinfo2().uordblks;
  ticks(500);
  const std::size_t after = mallinfo2().uordblks;
  std::printf("C++ heap in use: %zu bytes before, %zu after 10,000 failed requires\n", before, after);
  EXPECT_LT(after, before + 4096);
}

// The hand-over to new code, attacked through `memory`.
struct Reload {
  ScriptDir dir;
  Rng rng{1};
  TickWorld world;
  Requests requests;
  LuaEngine old{EngineLimits{}, &rng};
  LuaEngine fresh{EngineLimits{}, &rng};
  bool start(const std::string& body) {
    dir.write("main.lua", each(body));
    return old.load(dir.spec("main.lua", "b")) && old.tick(world.next(), requests) && old.tick(world.next(), requests);
  }
  bool reload(const std::string& body) {
    dir.write("main.lua", each(body));
    return fresh.load(dir.spec("main.lua", "b"), &old);
  }
};

TEST(HostileReload, MemorySetToNilStartsAfresh) {
  Reload r;
  ASSERT_TRUE(r.start("memory = nil")) << r.old.error().text();
  ASSERT_TRUE(r.reload("print(type(memory))")) << r.fresh.error().text();
  ASSERT_TRUE(r.fresh.tick(r.world.next(), r.requests)) << r.fresh.error().text();
  ASSERT_FALSE(r.requests.output.empty());
  EXPECT_EQ(r.requests.output[0].view(), "table");
}

TEST(HostileReload, SharedAndCyclicTablesAreCopiedOnce) {
  Reload r;
  ASSERT_TRUE(r.start(R"(if not memory[1] then
  local big = {}
  for i = 1, 60000 do big[i] = i end
  for i = 1, 8 do memory[i] = big end
  memory.self = memory
end)"))
      << r.old.error().text();
  ASSERT_TRUE(r.reload("print(#memory[1], rawequal(memory[1], memory[8]), rawequal(memory.self, memory))"))
      << r.fresh.error().text();
  ASSERT_TRUE(r.fresh.tick(r.world.next(), r.requests)) << r.fresh.error().text();
  ASSERT_FALSE(r.requests.output.empty());
  EXPECT_EQ(r.requests.output[0].view(), "60000\ttrue\ttrue");
  EXPECT_LT(r.fresh.heap().used(), 4U * 1024U * 1024U);
}

// A rejected reload whose top level loops stalled cognition 143 ms.
TEST(HostileReload, NewCodeThatLoopsAtLoadIsRejectedWithinTheReloadBudget) {
  Reload r;
  ASSERT_TRUE(r.start("print('old')")) << r.old.error().text();
  r.dir.write("main.lua", "while true do end\n");
  const double t0 = threadCpuMs();
  EXPECT_FALSE(r.fresh.load(r.dir.spec("main.lua", "b"), &r.old));
  const double cpuMs = threadCpuMs() - t0;
  EXPECT_TRUE(r.fresh.error().budget);
  EXPECT_EQ(r.fresh.error().line, 1) << r.fresh.error().text();
  EXPECT_LT(cpuMs, 2.0 * static_cast<double>(EngineLimits{}.reloadWallUs) / 1000.0);
  ASSERT_TRUE(r.old.tick(r.world.next(), r.requests)) << r.old.error().text();
  ASSERT_FALSE(r.requests.output.empty());
  EXPECT_EQ(r.requests.output[0].view(), "old");
}

}  // namespace
}  // namespace trot::behaviors
