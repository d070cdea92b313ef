// Lua behaviour host figures: tick time of the shipped team strategy (p50, p99, worst, which
// bounds the GC pauses, since Lua collects inside ticks), potential-field cost in Lua, and
// hot-reload latency (fresh state + load + smoke tick; and file write -> new code running
// through the LuaBehavior module with inotify).
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <vector>

#include "trot/behaviors/lua_behavior.hpp"
#include "trot/behaviors/lua_engine.hpp"
#include "trot/behaviors/scripted_world.hpp"
#include "trot/framework/blackboard.hpp"

#include <nlohmann/json.hpp>

namespace {

using namespace trot;
using namespace trot::behaviors;
using Clock = std::chrono::steady_clock;

const std::string kLib = std::string(TROT_SOURCE_DIR) + "/behaviors/lua";

// A lively world: player 3 with two teammates, the ball in front, an opponent.
constexpr const char* kWorld = R"(
period_ms: 40
kinematic: true
world:
  player: 3
  self: {x: -800, y: 300, theta: 0.2, confidence: 0.8}
  ball: {seen: true, fieldX: 600, fieldY: -200, vx: -2, vy: 1}
  teamBall: {valid: true, x: 600, y: -200}
  teammates:
    - {player: 1, x: -2450, y: 0, role: 1, ballDistance: 3100}
    - {player: 2, x: -1500, y: -600, role: 4, ballDistance: 2200}
  opponents: [{distance: 900, bearing: 0.1}]
  game: {state: playing, firstHalf: false, ourScore: 1, theirScore: 1, secsRemaining: 400}
)";

// The machine running the benchmarks is shared: thread CPU time is the tick's own cost, wall
// time adds whatever preempted it. Both are reported.
double threadCpuUs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

// Budgets out of the way: the benchmark measures, it does not police.
EngineLimits measuring() {
  EngineLimits l;
  l.tickWallUs = 10'000'000;
  l.loadWallUs = 60'000'000;
  return l;
}

void percentileCounters(benchmark::State& state, std::vector<double>& us, const std::string& prefix) {
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  state.counters[prefix + "p50_us"] = us[us.size() / 2];
  state.counters[prefix + "p99_us"] = us[us.size() * 99 / 100];
  state.counters[prefix + "max_us"] = us.back();
}

void BM_TeamTick(benchmark::State& state) {
  Rng rng(1);
  LuaEngine engine(measuring(), &rng);
  if (!engine.load({{kLib}, kLib + "/main.lua", "team"})) {
    state.SkipWithError(engine.error().text().c_str());
    return;
  }
  ScriptedWorld world;
  world.loadText(kWorld, "bench");
  Requests requests;
  std::vector<double> us;
  std::vector<double> cpu;
  std::vector<double> stepCpu;
  us.reserve(1 << 20);
  cpu.reserve(1 << 20);
  stepCpu.reserve(1 << 20);
  int n = 0;
  for (auto _ : state) {
    world.beginTick(++n);
    const auto t0 = Clock::now();
    const double c0 = threadCpuUs();
    const bool ok = engine.tick(world.input(), requests);
    cpu.push_back(threadCpuUs() - c0);
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    if (!ok) {
      state.SkipWithError(engine.error().text().c_str());
      return;
    }
    world.endTick(requests);
    // The collector's step between ticks, as the firmware runs it (LuaBehavior).
    const double g0 = threadCpuUs();
    engine.collectStep();
    stepCpu.push_back(threadCpuUs() - g0);
    // Walk around the field so that every process (approach, shoot, support) runs.
    if (n % 400 == 0) world.pose().pose = {-800.0F, 300.0F, 0.2F};
  }
  // The worst pause a full collection of this heap costs, beside the incremental steps between
  // ticks (gc_step_cpu_*) that play actually runs.
  std::vector<double> gc;
  std::vector<double> gcCpu;
  for (int i = 0; i < 20; ++i) {
    for (int k = 0; k < 200; ++k) {  // make garbage between collections, as play does
      world.beginTick(++n);
      engine.tick(world.input(), requests);
      world.endTick(requests);
      engine.collectStep();
    }
    const double c0 = threadCpuUs();
    gc.push_back(engine.collectGarbage());
    gcCpu.push_back(threadCpuUs() - c0);
  }
  percentileCounters(state, gc, "full_gc_wall_");
  percentileCounters(state, gcCpu, "full_gc_cpu_");
  percentileCounters(state, stepCpu, "gc_step_cpu_");
  percentileCounters(state, us, "wall_");
  percentileCounters(state, cpu, "cpu_");
  state.counters["heap_peak_kib"] = static_cast<double>(engine.heap().peak()) / 1024.0;
}
BENCHMARK(BM_TeamTick)->Iterations(20000)->Unit(benchmark::kMicrosecond);

// One evaluation of a positioning field (4 border segments, home, ball, 2 teammates) in Lua.
void BM_PotentialFieldLua(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "trot_bench_potential";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "main.lua") << R"(
local P = require("lib.potential")
local field = require("lib.field")
local objects = P.borders(field, 6, 150)
objects[#objects + 1] = P.point(-1000, 0, "gaussian", 3, 1800)
objects[#objects + 1] = P.point(600, -200, "gaussian", 0.6, 1200)
objects[#objects + 1] = P.point(-1500, -600, "gaussian", -2, 450)
objects[#objects + 1] = P.point(-2450, 0, "inverse", 800)
b = Behavior("b")
function b.init() b.setState("run") end
function b.run()
  local sx = 0
  for i = 1, 100 do local fx = P.force(objects, -800 + i, 300) sx = sx + fx end
  memory.sx = sx
end
)";
  Rng rng(1);
  LuaEngine engine(measuring(), &rng);
  if (!engine.load({{dir.string(), kLib}, (dir / "main.lua").string(), "b"})) {
    state.SkipWithError(engine.error().text().c_str());
    return;
  }
  FrameInfo frame;
  WorldInput input;
  input.frame = &frame;
  Requests requests;
  engine.tick(input, requests);
  double totalUs = 0.0;
  for (auto _ : state) {
    frame.time += 40'000'000;
    const double c0 = threadCpuUs();
    engine.tick(input, requests);
    totalUs += threadCpuUs() - c0;
  }
  state.counters["cpu_us_per_field_eval"] = totalUs / (100.0 * static_cast<double>(state.iterations()));
}
BENCHMARK(BM_PotentialFieldLua)->Unit(benchmark::kMicrosecond);

// Fresh state, whole library, carry-over and the smoke tick: what a reload costs between ticks.
void BM_ReloadEngine(benchmark::State& state) {
  Rng rng(1);
  ScriptedWorld world;
  world.loadText(kWorld, "bench");
  LuaEngine a(measuring(), &rng);
  LuaEngine b(measuring(), &rng);
  const LoadSpec spec{{kLib}, kLib + "/main.lua", "team"};
  a.load(spec);
  Requests requests;
  world.beginTick(1);
  a.tick(world.input(), requests);
  LuaEngine* active = &a;
  LuaEngine* fresh = &b;
  for (auto _ : state) {
    if (!fresh->load(spec, active) || !fresh->tick(world.input(), requests)) {
      state.SkipWithError(fresh->error().text().c_str());
      return;
    }
    std::swap(active, fresh);
    fresh->close();
  }
}
BENCHMARK(BM_ReloadEngine)->Unit(benchmark::kMillisecond);

// File written and closed -> the module's next cycle runs the new code (inotify, load, smoke
// tick, swap). Timed from the write's close to the end of that cycle.
void BM_HotReloadModule(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "trot_bench_reload";
  std::filesystem::remove_all(dir);
  std::filesystem::copy(kLib, dir, std::filesystem::copy_options::recursive);
  LuaBehaviorSettings s;
  s.folder = dir.string();
  s.limits = measuring();
  Declarations inputs;
  inputs.writes<FrameInfo>().writes<MotionInfo>().writes<RobotIdentity>();
  auto module = makeLuaBehavior(s);
  Declarations declared;
  module->declare(declared);
  declared.resolveOptionalReads(inputs.writeSet());
  Blackboard bb;
  inputs.createAll(bb);
  declared.createAll(bb);
  module->start(bb);
  std::uint64_t cycle = 0;
  auto run = [&] {
    auto& frame = bb.get<FrameInfo>();
    frame.cycle = ++cycle;
    frame.time = static_cast<hal::TimeNs>(cycle) * 40'000'000;
    ModuleContext context(bb, declared, "LuaBehavior");
    module->run(context);
  };
  run();
  const std::string rules = (dir / "rules" / "strategy_rules.lua").string();
  std::string text;
  {
    std::ifstream in(rules);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  int edit = 0;
  for (auto _ : state) {
    {
      std::ofstream out(rules);
      out << text << "-- edit " << ++edit << "\n";
    }
    run();
  }
  const auto stats = nlohmann::json::parse(module->statsJson());
  state.counters["reloads"] = stats["reloads"].get<double>();
  state.counters["reload_failures"] = stats["reload_failures"].get<double>();
  state.counters["reload_us_max"] = stats["reload_us_max"].get<double>();
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_HotReloadModule)->Unit(benchmark::kMillisecond)->Iterations(30);

}  // namespace

BENCHMARK_MAIN();
