#include "trot/behaviors/lua_engine.hpp"

#include <algorithm>
#include <cstring>

#include "lua_internal.hpp"

namespace trot::behaviors {
namespace {

using detail::engineOf;
constexpr int kHookStep = 1000;  // instructions between hook calls: cheap, yet fine-grained
constexpr int kCarryDepth = 8;

// Parses "file:line: message" as Lua positions errors.
bool parsePosition(std::string_view message, std::string& file, int& line) {
  for (std::size_t colon = message.find(':'); colon != std::string_view::npos; colon = message.find(':', colon + 1)) {
    std::size_t end = colon + 1;
    while (end < message.size() && message[end] >= '0' && message[end] <= '9') ++end;
    if (end > colon + 1 && end < message.size() && message[end] == ':') {
      file.assign(message.substr(0, colon));
      line = std::stoi(std::string(message.substr(colon + 1, end - colon - 1)));
      return true;
    }
  }
  return false;
}

// Message handler: adds the traceback. It runs at the point of the error, before unwinding.
int traceback(lua_State* L) {
  LuaEngine* e = engineOf(L);
  (void)e;
  lua_sethook(L, nullptr, 0, 0);  // the handler itself must not be aborted
  const char* msg = lua_tostring(L, 1);
  if (msg == nullptr) msg = luaL_tolstring(L, 1, nullptr);
  luaL_traceback(L, L, msg, 1);
  return 1;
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

LuaEngine::LuaEngine(EngineLimits limits, Rng* rng) : limits_(limits), rng_(rng) {
  running_.reserve(64);
  state_.reserve(64);
}

LuaEngine::~LuaEngine() { close(); }

void LuaEngine::close() {
  if (L_ != nullptr) lua_close(L_);
  L_ = nullptr;
}

void LuaEngine::hook(lua_State* L, lua_Debug* /*ar*/) {
  LuaEngine* e = engineOf(L);
  if (e->aborting_) {
    luaL_error(L, "tick aborted");  // every instruction after an abort raises again: pcall cannot hold it
    return;
  }
  e->instructions_ += kHookStep;
  const bool over = e->instructions_ > e->instructionBudget_;
  if (!over && std::chrono::steady_clock::now() < e->deadline_) return;
  e->aborting_ = true;
  lua_sethook(L, &LuaEngine::hook, LUA_MASKCOUNT, 1);
  luaL_where(L, 0);  // level 0 in a hook: the function that was running
  e->error_.message = std::string(lua_tostring(L, -1)) +
                      (over ? "over the instruction budget (" + std::to_string(e->instructionBudget_) + " instructions)"
                            : "over the wall-clock budget of the tick");
  lua_pop(L, 1);
  lua_pushstring(L, e->error_.message.c_str());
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
  const char* raw = lua_tostring(L_, -1);
  const std::string text = raw != nullptr ? raw : "(error object is not a string)";
  const std::string budgetMessage = aborting_ ? error_.message : std::string();
  error_ = {};
  const std::size_t tb = text.find("\nstack traceback:");
  error_.message = text.substr(0, tb);
  if (tb != std::string::npos) error_.traceback = text.substr(tb + 1);
  if (aborting_) {
    error_.budget = true;
    error_.message = budgetMessage;
  }
  if (status == LUA_ERRMEM) {
    error_.memory = true;
    error_.message = "out of Lua memory (cap " + std::to_string(limits_.memoryBytes / 1024) + " KiB)";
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

bool LuaEngine::load(const LoadSpec& spec, LuaEngine* carry) {
  close();
  error_ = {};
  running_.clear();
  state_.clear();
  dirs_ = spec.searchDirs;
  entry_ = spec.entry;
  heap_ = std::make_unique<CappedAllocator>(limits_.memoryBytes);
  L_ = lua_newstate(&CappedAllocator::allocate, heap_.get());
  if (L_ == nullptr) {
    error_.message = "cannot create a Lua state within the memory cap";
    return false;
  }
  detail::setEngineOf(L_, this);
  lua_pushcfunction(L_, setupState);
  if (!protectedCall(0, 0, limits_.loadInstructions, limits_.loadWallUs)) {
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
  if (!protectedCall(0, 0, limits_.loadInstructions, limits_.loadWallUs)) {
    close();
    return false;
  }
  lua_pushcfunction(L_, loadAll);
  lua_pushstring(L_, spec.entry.c_str());
  lua_pushstring(L_, spec.root.c_str());
  lua_pushnil(L_);
  if (carry != nullptr && carry->loaded()) {
    // memory: copied whole; the running behaviour: through the old core's export().
    lua_getglobal(carry->L_, "memory");
    detail::copyValue(carry->L_, -1, L_, kCarryDepth);
    lua_pop(carry->L_, 1);
    lua_setglobal(L_, "memory");
    lua_rawgeti(carry->L_, LUA_REGISTRYINDEX, carry->refExport_);
    if (carry->protectedCall(0, 1, limits_.tickInstructions, limits_.tickWallUs)) {
      lua_pop(L_, 1);
      detail::copyValue(carry->L_, -1, L_, kCarryDepth);
      lua_pop(carry->L_, 1);
    }
  }
  lua_pushnumber(L_, carry != nullptr ? carry->lastTime_ : 0.0);
  if (!protectedCall(4, 1, limits_.loadInstructions, limits_.loadWallUs)) {
    close();
    return false;
  }
  const int core = lua_gettop(L_);
  auto ref = [this, core](const char* name) {
    lua_getfield(L_, core, name);
    return luaL_ref(L_, LUA_REGISTRYINDEX);
  };
  refTick_ = ref("tick");
  refRunning_ = ref("running");
  refCalls_ = ref("calls");
  refExport_ = ref("export");
  refImport_ = ref("import");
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
