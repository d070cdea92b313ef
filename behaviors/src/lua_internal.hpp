#pragma once
// Pieces of the Lua host shared between its source files; not a public interface.
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <lua.hpp>
#include <span>
#include <string_view>

#include "trot/behaviors/lua_engine.hpp"

namespace trot::behaviors::detail {

// Lua keeps LUA_EXTRASPACE bytes before each state for the host; the engine keeps itself there.
// Copied in and out byte-wise: a pointer cast of that char address is a -Wcast-align warning on
// 32-bit ARM, though Lua aligns the space for any type.
inline LuaEngine* engineOf(lua_State* L) {
  LuaEngine* engine = nullptr;
  std::memcpy(&engine, reinterpret_cast<char*>(L) - LUA_EXTRASPACE, sizeof engine);
  return engine;
}
inline void setEngineOf(lua_State* L, LuaEngine* engine) {
  std::memcpy(reinterpret_cast<char*>(L) - LUA_EXTRASPACE, &engine, sizeof engine);
}

struct ApiEntry {
  const char* name;      // trot.<name>
  lua_CFunction fn;
  const char* signature;
  const char* doc;
};
std::span<const ApiEntry> apiEntries();
// trot.trap.* (lua_trap.cpp); installTrapApi sets the table as field `trap` of the table on top.
std::span<const ApiEntry> trapApiEntries();
void installTrapApi(lua_State* L);

struct WorldField {
  const char* path;  // e.g. "ball.fieldX"
  const char* type;
  const char* doc;
};
std::span<const WorldField> worldFields();

// One field of a metatable the host sets: a C function, with the value at stack index
// `upvalue` (absolute) as its one upvalue unless that is 0; with no function, the value at
// `upvalue` itself (e.g. a table as __index).
struct MetaField {
  const char* name;
  lua_CFunction fn;
  int upvalue = 0;
};
// Sets a metatable of `fields` on the table at the top of the stack. With `lock`, the metatable
// is sealed: its __metatable is that string, which getmetatable returns instead of it and which
// makes setmetatable refuse to replace it.
void setMetatable(lua_State* L, std::initializer_list<MetaField> fields, const char* lock = nullptr);

// Installs the whitelisted libraries, print, require, math.random and the trot table.
void installSandbox(lua_State* L);
// Reading an undefined global becomes an error ("used before it is defined").
void makeGlobalsStrict(lua_State* L);
// Builds the world's raw tables and read-only proxies; leaves the proxy on the stack.
void createWorld(lua_State* L, int refs[], int capacity);
void fillWorld(lua_State* L, const int refs[], const WorldInput& world);
constexpr int kWorldRefCount = 24;
constexpr int kWorldProxyRef = 22;  // the registry reference of the world proxy

// Copies the value at `index` of `from` onto the top of `to` (nil, booleans, numbers, strings and
// tables of those, `depth` levels deep); anything else becomes nil. `seen` (an absolute index in
// `to`) is an empty table the copy uses as its identity map: shared tables and cycles are
// copied once. Allocates in `to`: call it protected there.
void copyValue(lua_State* from, int index, lua_State* to, int depth, int seen);
// The host's replacements for library functions that loop in C (lua_capped.cpp): installed over
// the string and table libraries, they check sizes before work and the tick's budget while they
// work.
void installCappedLibrary(lua_State* L);

}  // namespace trot::behaviors::detail
