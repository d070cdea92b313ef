#pragma once
// One sandboxed Lua state running the behaviour system: capped heap, whitelisted libraries,
// require only inside the search folders, an instruction-count hook (backed by a wall-clock
// check on the cost clock) that aborts an over-budget tick so that pcall cannot catch it.
// Hot reload builds a second engine and swaps; an engine is reusable through load().
#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "trot/behaviors/capped_allocator.hpp"
#include "trot/behaviors/requests.hpp"
#include "trot/behaviors/world_input.hpp"
#include "trot/framework/parameters.hpp"
#include "trot/util/rng.hpp"

struct lua_State;
struct lua_Debug;

namespace trot::behaviors {

class TrapPlay;

// The sandbox's budgets (docs/parameters.md#behavior). The wall-clock budgets back up the
// instruction counts, on the steady clock.
#define TROT_ENGINE_LIMITS(P)                                                                               \
  P(param::KibAsBytes, memoryBytes, "behavior.lua.memory_kib", 8192, (256, 262144), "KiB",                  \
    "cap of the Lua heap (the capped allocator refuses more)")                                              \
  P(param::UInt64, tickInstructions, "behavior.lua.tick_instructions", 500000, (1000, 1000000000), "",      \
    "Lua instructions one tick may run before it is aborted")                                               \
  P(param::Int64, tickWallUs, "behavior.lua.tick_wall_us", 20000, (100, 10000000), "us",                    \
    "wall-clock time one tick may take before it is aborted")                                               \
  P(param::UInt64, loadInstructions, "behavior.lua.load_instructions", 50000000, (1000, 2000000000), "",    \
    "Lua instructions that loading the scripts may run")                                                    \
  P(param::Int64, loadWallUs, "behavior.lua.load_wall_us", 500000, (1000, 60000000), "us",                  \
    "wall-clock time that loading the scripts may take")                                                    \
  P(param::UInt64, reloadInstructions, "behavior.lua.reload_instructions", 5000000, (1000, 2000000000), "", \
    "Lua instructions that a hot reload (in the cognition cycle) may run to load the new code")             \
  P(param::Int64, reloadWallUs, "behavior.lua.reload_wall_us", 20000, (1000, 60000000), "us",               \
    "wall-clock time that a hot reload may take to load the new code")

struct EngineLimits {
  TROT_PARAMETERS(EngineLimits, TROT_ENGINE_LIMITS)
};

struct LoadSpec {
  std::vector<std::string> searchDirs;  // require looks here, in order; the core lives in one of them
  std::string entry;                    // script run after the core
  std::string root;                     // behaviour or strategy function that each tick runs
};

struct ScriptError {
  std::string message;  // first line, with file:line when Lua knows it
  std::string file;
  int line = 0;
  std::string traceback;
  bool budget = false;       // over the instruction or wall-clock budget
  bool memory = false;       // the capped allocator refused
  std::string text() const;  // message and traceback, for logs and stats
};

class LuaEngine {
 public:
  LuaEngine(EngineLimits limits, Rng* rng);
  ~LuaEngine();
  LuaEngine(const LuaEngine&) = delete;
  LuaEngine& operator=(const LuaEngine&) = delete;

  // Builds a fresh state: core, entry script, root. `carry` (may be null) hands over its memory
  // table and the running behaviour. On failure the engine is empty and error() says why.
  bool load(const LoadSpec& spec, LuaEngine* carry = nullptr);
  bool loaded() const { return L_ != nullptr; }
  void close();

  // One decision cycle. On failure requests hold nothing useful and error() says why.
  bool tick(const WorldInput& world, Requests& requests);

  const ScriptError& error() const { return error_; }
  // The running behaviour path (e.g. "guard_combo/guard_down") and its state after the last tick.
  const std::string& running() const { return running_; }
  const std::string& state() const { return state_; }
  // Names of the behaviour functions called in the last tick, in order.
  const std::vector<std::string>& calls() const { return calls_; }
  void setRecordCalls(bool on) { recordCalls_ = on; }
  // A full garbage collection now; returns its cost-clock duration in µs (the worst GC pause).
  double collectGarbage();
  // The collector does not run inside ticks (it is stopped after load): this is its
  // incremental step for what the ticks since the last step allocated, called between ticks so
  // that the pause can be measured and budgeted apart from the behaviour. Lua's emergency
  // collection still runs inside a tick if the heap cap is reached.
  void collectStep();
  const CappedAllocator& heap() const { return *heap_; }
  const EngineLimits& limits() const { return limits_; }
  // For the host's C functions that loop (lua_capped.cpp): raises the tick's budget error when
  // the wall-clock budget is spent or the tick is already being aborted. Only inside a call.
  void checkBudget(lua_State* L);

  // For the bindings (lua_bindings.cpp).
  Requests* currentRequests() const { return requests_; }
  const WorldInput* currentWorld() const { return world_; }
  Rng& rng() { return *rng_; }
  // The trap in play (trot.trap.*), owned by the module; null: the hand-timed trap's defaults.
  void setTrap(const TrapPlay* trap) { trap_ = trap; }
  const TrapPlay* trap() const { return trap_; }
  const std::vector<std::string>& searchDirs() const { return dirs_; }

 private:
  bool protectedCall(int args, int results, std::uint64_t instructionBudget, std::int64_t wallUs);
  void captureError(int status);
  void carryFrom(LuaEngine& carry);
  static void hook(lua_State* L, lua_Debug* ar);
  void abortTick(lua_State* L, int level, const char* why, bool withCount = false);  // raises: never returns
  void noteMemoryPosition(lua_State* L, lua_Debug* ar);

  EngineLimits limits_;
  Rng* rng_;
  const TrapPlay* trap_ = nullptr;
  std::unique_ptr<CappedAllocator> heap_;
  lua_State* L_ = nullptr;
  std::size_t allocatedAtStep_ = 0;  // heap_->allocated() at the last collectStep()
  std::vector<std::string> dirs_;
  std::string entry_;
  ScriptError error_;
  std::string running_;
  std::string state_;
  std::vector<std::string> calls_;
  bool recordCalls_ = false;
  Requests* requests_ = nullptr;
  const WorldInput* world_ = nullptr;
  // Budget bookkeeping for the hook.
  std::uint64_t instructions_ = 0;
  std::uint64_t instructionBudget_ = 0;
  std::chrono::steady_clock::time_point deadline_{};
  bool aborting_ = false;
  bool memoryAbort_ = false;             // the abort is the heap's soft cap, not the clock or the count
  std::array<char, 160> memoryWhere_{};  // last "file:line" the hook saw while the heap was near its cap
  double lastTime_ = 0.0;                // world time of the last tick, handed to new code on reload
  // Registry references to the core's functions and the world's raw tables.
  int refTick_ = -2;
  int refRunning_ = -2;
  int refCalls_ = -2;
  int refExport_ = -2;
  int refImport_ = -2;
  std::array<int, 24> worldRefs_{};
};

}  // namespace trot::behaviors
