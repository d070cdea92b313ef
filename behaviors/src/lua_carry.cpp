// Copies plain data between two Lua states, for the hot-reload hand-over (memory table and the
// running behaviour). Functions and userdata do not cross: new code brings its own.
#include "lua_internal.hpp"

namespace trot::behaviors::detail {
namespace {

bool plainKey(int type) { return type == LUA_TSTRING || type == LUA_TNUMBER || type == LUA_TBOOLEAN; }
bool plainValue(int type) { return plainKey(type) || type == LUA_TTABLE; }

// The copy of the table at `index` of `from`, through the identity map: a table met again
// (shared or in a cycle) is the copy made the first time, so the copy has the original's shape
// and costs what the original holds, however often its tables are referenced.
void copyTable(lua_State* from, int index, lua_State* to, int depth, int seen) {
  const void* id = lua_topointer(from, index);
  if (lua_rawgetp(to, seen, id) != LUA_TNIL) return;
  lua_pop(to, 1);
  if (depth <= 0 || !lua_checkstack(from, 4) || !lua_checkstack(to, 6)) {
    lua_pushnil(to);
    return;
  }
  lua_newtable(to);
  lua_pushvalue(to, -1);
  lua_rawsetp(to, seen, id);
  lua_pushnil(from);
  while (lua_next(from, index) != 0) {
    if (plainKey(lua_type(from, -2)) && plainValue(lua_type(from, -1))) {
      copyValue(from, -2, to, 1, seen);
      copyValue(from, -1, to, depth - 1, seen);
      if (lua_isnil(to, -1))
        lua_pop(to, 2);
      else
        lua_rawset(to, -3);
    }
    lua_pop(from, 1);
  }
}

}  // namespace

void copyValue(lua_State* from, int index, lua_State* to, int depth, int seen) {
  index = lua_absindex(from, index);
  switch (lua_type(from, index)) {
    case LUA_TBOOLEAN:
      lua_pushboolean(to, lua_toboolean(from, index));
      return;
    case LUA_TNUMBER:
      if (lua_isinteger(from, index))
        lua_pushinteger(to, lua_tointeger(from, index));
      else
        lua_pushnumber(to, lua_tonumber(from, index));
      return;
    case LUA_TSTRING: {
      std::size_t n = 0;
      const char* s = lua_tolstring(from, index, &n);
      lua_pushlstring(to, s, n);
      return;
    }
    case LUA_TTABLE:
      copyTable(from, index, to, depth, seen);
      return;
    default:
      break;
  }
  lua_pushnil(to);
}

}  // namespace trot::behaviors::detail
