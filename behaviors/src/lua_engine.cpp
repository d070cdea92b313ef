#include "trot/behaviors/lua_engine.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <string_view>

#include "lua_internal.hpp"

namespace trot::behaviors {
namespace {

using detail::engineOf;
// Instructions between hook calls, which count the instruction budget and check the heap. Every
// kClockEvery-th call reads the steady clock, so a tick overruns its wall budget by at most
// kHookStep * kClockEvery instructions (the host's looping C functions check on their own).
constexpr int kHookStep = 200;
constexpr std::uint64_t kClockEvery = 5;
constexpr int kCarryDepth = 8;
// What of an error reaches last_error, stderr and the log: a script can raise megabytes.
constexpr std::size_t kMessageMax = 1024;
constexpr std::size_t kTracebackMax = 4096;

// Parses "file:line: message" as Lua positions errors. A line number that does not fit an int
// is no position (a script can raise any text).
bool parsePosition(std::string_view message, std::string& file, int& line) {
  for (std::size_t colon = message.find(':'); colon != std::string_view::npos; colon = message.find(':', colon + 1)) {
    std::size_t end = colon + 1;
    while (end < message.size() && message[end] >= '0' && message[end] <= '9') ++end;
    if (end > colon + 1 && end < message.size() && message[end] == ':') {
      int value = 0;
      const auto [ptr, ec] = std::from_chars(message.data() + colon + 1, message.data() + end, value);
      if (ec != std::errc() || ptr != message.data() + end) continue;
      file.assign(message.substr(0, colon));
      line = value;
      return true;
    }
  }
  return false;
}

std::string clipped(std::string_view text, std::size_t max) {
  if (text.size() <= max) return std::string(text);
  return std::string(text.substr(0, max)) + "... (" + std::to_string(text.size()) + " bytes in all)";
}

// Message handler: adds the traceback, at the point of the error, before unwinding. The hook
// stays armed: a __tostring it calls and the __close handlers that run while the error unwinds
// are script code under the tick's budget like any other.
int traceback(lua_State* L) {
  const char* msg = lua_tostring(L, 1);
  if (msg == nullptr) msg = luaL_tolstring(L, 1, nullptr);
  const std::size_t n = std::strlen(msg);
  if (n > kMessageMax) {
    lua_pushlstring(L, msg, kMessageMax);
    lua_pushfstring(L, "... (%I bytes in all)", static_cast<lua_Integer>(n));
    lua_concat(L, 2);
    msg = lua_tostring(L, -1);
  }
  luaL_traceback(L, L, msg, 1);
  return 1;
}

// Carry-over, old state: its memory table (raw: `memory = nil` reads as nil, not as the strict
// globals' error) and the running behaviour through the core's export().
int exportCarry(lua_State* L) {
  lua_rawgeti(L, LUA_REGISTRYINDEX, LUA_RIDX_GLOBALS);
  lua_pushliteral(L, "memory");
  lua_rawget(L, -2);
  lua_remove(L, -2);
  lua_rawgeti(L, LUA_REGISTRYINDEX, static_cast<int>(lua_tointeger(L, 1)));
  lua_call(L, 0, 1);
  return 2;
}

// Carry-over, new state: copies the old state's two values (its stack top) over, with one
// identity map so that shared and cyclic tables stay shared. Sets `memory`, returns the export.
int importCarry(lua_State* L) {
  auto* from = static_cast<lua_State*>(lua_touserdata(L, 1));
  lua_newtable(L);
  const int seen = lua_gettop(L);
  detail::copyValue(from, -2, L, kCarryDepth, seen);
  if (!lua_istable(L, -1)) {
    lua_pop(L, 1);
    lua_newtable(L);
  }
  lua_setglobal(L, "memory");
  detail::copyValue(from, -1, L, kCarryDepth, seen);
  return 1;
}

int panic(lua_State* L) {
  const char* msg = lua_tostring(L, -1);
  std::fprintf(stderr, "trot: unprotected Lua error, aborting: %.*s\n", static_cast<int>(kMessageMax),
               msg != nullptr ? msg : "(not a string)");
  return 0;  // Lua aborts
}

// trot.where(level): "file:line" of a caller, so the core can name where a behaviour was defined.
int where(lua_State* L) {
  const auto level = static_cast<int>(luaL_optinteger(L, 1, 1));
  luaL_where(L, level);
  std::size_t n = 0;
  const char* s = lua_tolstring(L, -1, &n);
  // luaL_where ends in ": "; drop it.
  lua_pushlstring(L, s, n >= 2 ? n - 2 : n);
  return 1;
}

int setupState(lua_State* L) {
  detail::installSandbox(L);
  lua_getglobal(L, "trot");
  lua_pushcfunction(L, where);
  lua_setfield(L, -2, "where");
  lua_pop(L, 1);
  return 0;
}

// Arguments: entry path, root name, carry table or nil, carry time.
int loadAll(lua_State* L) {
  LuaEngine* e = engineOf(L);
  (void)e;
  lua_getglobal(L, "require");
  lua_pushliteral(L, "core.behavior");
  lua_call(L, 1, 1);
  const int core = lua_gettop(L);
  if (!lua_istable(L, core)) return luaL_error(L, "core.behavior did not return its module table");
  for (const char* name : {"Behavior", "NonstopBehavior", "ComboBehavior"}) {
    lua_getfield(L, core, name);
    lua_setglobal(L, name);
  }
  detail::makeGlobalsStrict(L);
  if (luaL_loadfilex(L, lua_tostring(L, 1), "t") != LUA_OK) return lua_error(L);
  lua_call(L, 0, 0);
  lua_getfield(L, core, "setRoot");
  lua_pushvalue(L, 2);
  lua_call(L, 1, 0);
  if (!lua_isnil(L, 3)) {
    lua_getfield(L, core, "import");
    lua_pushvalue(L, 3);
    lua_pushvalue(L, 4);
    lua_call(L, 2, 0);
  }
  lua_pushvalue(L, core);
  return 1;
}

}  // namespace

std::string ScriptError::text() const { return traceback.empty() ? message : message + "\n" + traceback; }

// The heap's region is set aside with the engine, once: a hot reload in the cognition cycle must
// not take 16 MiB from malloc (and, under mlockall, fault in and lock all of it).
LuaEngine::LuaEngine(EngineLimits limits, Rng* rng)
    : limits_(limits), rng_(rng), heap_(std::make_unique<CappedAllocator>(limits.memoryBytes)) {
  running_.reserve(64);
  state_.reserve(64);
}

LuaEngine::~LuaEngine() { close(); }

void LuaEngine::close() {
  if (L_ != nullptr) lua_close(L_);
  L_ = nullptr;
}

void LuaEngine::hook(lua_State* L, lua_Debug* ar) {
  LuaEngine* e = engineOf(L);
  if (e->aborting_) {
    luaL_error(L, "tick aborted");  // every instruction after an abort raises again: pcall cannot hold it
    return;
  }
  e->instructions_ += kHookStep;
  if (e->heap_->used() > e->heap_->limit() / 2) e->noteMemoryPosition(L, ar);
  // Past the soft cap: first the emergency collection Lua would run at the hard cap (the
  // collector is stopped between steps, so the heap holds garbage), then the error.
  if (e->heap_->overSoftLimit()) lua_gc(L, LUA_GCCOLLECT);
  if (e->heap_->overSoftLimit()) {
    e->memoryAbort_ = true;
    e->abortTick(L, 0, nullptr);
  }
  if (e->instructions_ > e->instructionBudget_) e->abortTick(L, 0, "over the instruction budget", true);
  if (e->instructions_ % (kHookStep * kClockEvery) == 0 && std::chrono::steady_clock::now() >= e->deadline_)
    e->abortTick(L, 0, "over the wall-clock budget of the tick");
}

void LuaEngine::checkBudget(lua_State* L) {
  if (aborting_ || std::chrono::steady_clock::now() >= deadline_)
    abortTick(L, 1, "over the wall-clock budget of the tick (in a library function)");
}

void LuaEngine::noteMemoryPosition(lua_State* L, lua_Debug* ar) {
  if (lua_getinfo(L, "Sl", ar) == 0 || ar->currentline <= 0) return;
  std::snprintf(memoryWhere_.data(), memoryWhere_.size(), "%s:%d", ar->short_src, ar->currentline);
}

// `level` 0 in the hook (the script function that was running), 1 in a C function (its caller).
void LuaEngine::abortTick(lua_State* L, int level, const char* why, bool withCount) {
  aborting_ = true;
  lua_sethook(L, &LuaEngine::hook, LUA_MASKCOUNT, 1);
  luaL_where(L, level);
  std::string& m = error_.message;
  m.assign(lua_tostring(L, -1));
  lua_pop(L, 1);
  if (why != nullptr) {
    m += why;
    if (withCount) m += " (" + std::to_string(instructionBudget_) + " instructions)";
  } else {
    m += "out of Lua memory (cap " + std::to_string(limits_.memoryBytes / 1024) + " KiB)";
  }
  lua_pushstring(L, m.c_str());
  lua_error(L);
}

bool LuaEngine::protectedCall(int args, int results, std::uint64_t instructionBudget, std::int64_t wallUs) {
  lua_State* L = L_;
  const int base = lua_gettop(L) - args;  // the function's index
  lua_pushcfunction(L, traceback);
  lua_insert(L, base);
  instructions_ = 0;
  instructionBudget_ = instructionBudget;
  deadline_ = std::chrono::steady_clock::now() + std::chrono::microseconds(wallUs);
  aborting_ = false;
  memoryAbort_ = false;
  memoryWhere_[0] = '\0';
  if (!error_.message.empty()) error_ = {};
  lua_sethook(L, &LuaEngine::hook, LUA_MASKCOUNT, kHookStep);
  const int status = lua_pcall(L, args, results, base);
  lua_sethook(L, nullptr, 0, 0);
  if (status != LUA_OK) {
    captureError(status);
    lua_settop(L, base - 1);
    aborting_ = false;
    return false;
  }
  lua_remove(L, base);
  aborting_ = false;
  return true;
}

void LuaEngine::captureError(int status) {
  std::size_t n = 0;
  const char* raw = lua_tolstring(L_, -1, &n);
  const std::string_view text = raw != nullptr ? std::string_view(raw, n) : "(error object is not a string)";
  const std::string abortMessage = aborting_ ? error_.message : std::string();
  error_ = {};
  const std::size_t tb = text.find("\nstack traceback:");
  error_.message = clipped(text.substr(0, tb), 2 * kMessageMax);  // the handler cut it already
  if (tb != std::string::npos) error_.traceback = clipped(text.substr(tb + 1), kTracebackMax);
  if (aborting_) {
    error_.budget = !memoryAbort_;
    error_.memory = memoryAbort_;
    error_.message = abortMessage;
  }
  if (status == LUA_ERRMEM) {
    // Lua raises a bare memory error (no handler, no position) when one burst of allocations
    // between two hook calls reaches the hard cap: name the last line the hook saw near the cap.
    error_.memory = true;
    error_.message = "out of Lua memory (cap " + std::to_string(limits_.memoryBytes / 1024) + " KiB)";
    if (memoryWhere_[0] != '\0') error_.message = std::string(memoryWhere_.data()) + ": " + error_.message;
  }
  if (!parsePosition(error_.message, error_.file, error_.line)) {
    // No position in the message (e.g. a core error): the first script frame of the traceback,
    // else the entry script itself.
    const std::string_view trace(error_.traceback);
    for (std::size_t nl = trace.find("\n\t"); nl != std::string_view::npos; nl = trace.find("\n\t", nl + 2)) {
      std::string file;
      int line = 0;
      if (parsePosition(trace.substr(nl + 2, trace.find('\n', nl + 2) - nl - 2), file, line) &&
          !file.ends_with("core/behavior.lua")) {
        error_.file = file;
        error_.line = line;
        break;
      }
    }
    if (error_.file.empty()) error_.file = entry_;
  }
}

// The old engine's memory and running behaviour, copied into this (new) state: both sides
// protected, so a script's `memory = nil`, a cycle or a heap cap is an error, never a panic. On
// failure the new code starts afresh (a broken old state must not block the fix). Leaves the
// export's copy, or nil, on this state's stack.
void LuaEngine::carryFrom(LuaEngine& carry) {
  lua_pushcfunction(carry.L_, exportCarry);  // light C functions: pushing them allocates nothing
  lua_pushinteger(carry.L_, carry.refExport_);
  if (!carry.protectedCall(1, 2, limits_.tickInstructions, limits_.tickWallUs)) {
    spdlog::warn("lua: reload starts afresh: reading the old code's state failed: {}", carry.error_.message);
    lua_pushnil(L_);
    return;
  }
  lua_pushcfunction(L_, importCarry);
  lua_pushlightuserdata(L_, carry.L_);
  if (!protectedCall(1, 1, limits_.reloadInstructions, limits_.reloadWallUs)) {
    spdlog::warn("lua: reload starts afresh: copying the old code's state failed: {}", error_.message);
    error_ = {};
    lua_gc(L_, LUA_GCCOLLECT);  // the part copied is garbage now
    lua_pushnil(L_);
  }
  lua_pop(carry.L_, 2);
}

bool LuaEngine::load(const LoadSpec& spec, LuaEngine* carry) {
  close();
  error_ = {};
  running_.clear();
  state_.clear();
  dirs_ = spec.searchDirs;
  entry_ = spec.entry;
  heap_->reset();
  L_ = lua_newstate(&CappedAllocator::allocate, heap_.get());
  if (L_ == nullptr) {
    error_.message = "cannot create a Lua state within the memory cap";
    return false;
  }
  lua_atpanic(L_, panic);
  detail::setEngineOf(L_, this);
  // A reload runs inside a cognition cycle: it gets a budget that fits one.
  const bool reload = carry != nullptr && carry->loaded();
  const std::uint64_t instructions = reload ? limits_.reloadInstructions : limits_.loadInstructions;
  const std::int64_t wallUs = reload ? limits_.reloadWallUs : limits_.loadWallUs;
  lua_pushcfunction(L_, setupState);
  if (!protectedCall(0, 0, instructions, wallUs)) {
    close();
    return false;
  }
  // World first, so that the entry script's top level can already read it.
  lua_pushcfunction(L_, [](lua_State* L) -> int {
    LuaEngine* e = engineOf(L);
    detail::createWorld(L, e->worldRefs_.data(), static_cast<int>(e->worldRefs_.size()));
    lua_setglobal(L, "world");
    lua_newtable(L);
    lua_setglobal(L, "memory");
    return 0;
  });
  if (!protectedCall(0, 0, instructions, wallUs)) {
    close();
    return false;
  }
  lua_pushcfunction(L_, loadAll);
  lua_pushstring(L_, spec.entry.c_str());
  lua_pushstring(L_, spec.root.c_str());
  if (reload)
    carryFrom(*carry);
  else
    lua_pushnil(L_);
  lua_pushnumber(L_, carry != nullptr ? carry->lastTime_ : 0.0);
  if (!protectedCall(4, 1, instructions, wallUs)) {
    close();
    return false;
  }
  // The core's functions, kept in the registry (protected: luaL_ref allocates).
  lua_pushcfunction(L_, [](lua_State* L) -> int {
    LuaEngine* e = engineOf(L);
    auto ref = [L](const char* name) {
      lua_getfield(L, 1, name);
      return luaL_ref(L, LUA_REGISTRYINDEX);
    };
    e->refTick_ = ref("tick");
    e->refRunning_ = ref("running");
    e->refCalls_ = ref("calls");
    e->refExport_ = ref("export");
    e->refImport_ = ref("import");
    return 0;
  });
  lua_insert(L_, -2);
  if (!protectedCall(1, 0, instructions, wallUs)) {
    close();
    return false;
  }
  lua_settop(L_, 0);
  lua_gc(L_, LUA_GCSTOP);
  allocatedAtStep_ = heap_->allocated();
  return true;
}

void LuaEngine::collectStep() {
  if (L_ == nullptr) return;
  const std::size_t kib = (heap_->allocated() - allocatedAtStep_ + 1023) / 1024;
  allocatedAtStep_ = heap_->allocated();
  if (kib > 0) lua_gc(L_, LUA_GCSTEP, static_cast<int>(std::min<std::size_t>(kib, 1U << 20)));
  // Past the soft cap every tick would abort at once: see whether it was garbage.
  if (heap_->overSoftLimit()) lua_gc(L_, LUA_GCCOLLECT);
}

double LuaEngine::collectGarbage() {
  if (L_ == nullptr) return 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  lua_gc(L_, LUA_GCCOLLECT);
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
}

bool LuaEngine::tick(const WorldInput& world, Requests& requests) {
  requests.beginTick();
  if (L_ == nullptr) {
    error_ = {};
    error_.message = "no behaviour code is loaded";
    return false;
  }
  world_ = &world;
  requests_ = &requests;
  lastTime_ = world.frame != nullptr ? static_cast<double>(world.frame->time) * 1e-9 : 0.0;
  lua_pushcfunction(L_, [](lua_State* L) -> int {
    LuaEngine* e = engineOf(L);
    detail::fillWorld(L, e->worldRefs_.data(), *e->world_);
    lua_rawgeti(L, LUA_REGISTRYINDEX, e->refTick_);
    lua_pushnumber(L, e->world_->frame != nullptr ? static_cast<double>(e->world_->frame->time) * 1e-9 : 0.0);
    lua_rawgeti(L, LUA_REGISTRYINDEX, e->worldRefs_[detail::kWorldProxyRef]);
    lua_call(L, 2, 0);
    lua_rawgeti(L, LUA_REGISTRYINDEX, e->refRunning_);
    lua_call(L, 0, 2);
    e->running_.assign(lua_tostring(L, -2) != nullptr ? lua_tostring(L, -2) : "");
    e->state_.assign(lua_tostring(L, -1) != nullptr ? lua_tostring(L, -1) : "");
    lua_pop(L, 2);
    if (e->recordCalls_) {
      lua_rawgeti(L, LUA_REGISTRYINDEX, e->refCalls_);
      lua_call(L, 0, 2);
      const lua_Integer n = lua_tointeger(L, -1);
      e->calls_.clear();
      for (lua_Integer i = 1; i <= n; ++i) {
        lua_rawgeti(L, -2, i);
        e->calls_.emplace_back(lua_tostring(L, -1) != nullptr ? lua_tostring(L, -1) : "?");
        lua_pop(L, 1);
      }
      lua_pop(L, 2);
    }
    return 0;
  });
  const bool ok = protectedCall(0, 0, limits_.tickInstructions, limits_.tickWallUs);
  requests_ = nullptr;
  return ok;
}

}  // namespace trot::behaviors
