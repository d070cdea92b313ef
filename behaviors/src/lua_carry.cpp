// Copies plain data between two Lua states, for the hot-reload hand-over (memory table and the
// running behaviour). Functions and userdata do not cross: new code brings its own.
#include "lua_internal.hpp"

namespace trot::behaviors::detail {

void copyValue(lua_State* from, int index, lua_State* to, int depth) {
  index = lua_absindex(from, index);
  switch (lua_type(from, index)) {
    case LUA_TBOOLEAN: lua_pushboolean(to, lua_toboolean(from, index)); return;
    case LUA_TNUMBER:
      if (lua_isinteger(from, index)) lua_pushinteger(to, lua_tointeger(from, index));
      else lua_pushnumber(to, lua_tonumber(from, index));
      return;
    case LUA_TSTRING: {
      std::size_t n = 0;
      const char* s = lua_tolstring(from, index, &n);
      lua_pushlstring(to, s, n);
      return;
    }
    case LUA_TTABLE:
      if (depth <= 0) break;
      lua_newtable(to);
      lua_pushnil(from);
      while (lua_next(from, index) != 0) {
        const int keyType = lua_type(from, -2);
        const int valueType = lua_type(from, -1);
        const bool plainKey = keyType == LUA_TSTRING || keyType == LUA_TNUMBER || keyType == LUA_TBOOLEAN;
        const bool plainValue = valueType == LUA_TSTRING || valueType == LUA_TNUMBER || valueType == LUA_TBOOLEAN ||
                                valueType == LUA_TTABLE;
        if (plainKey && plainValue) {
          copyValue(from, -2, to, 1);
          copyValue(from, -1, to, depth - 1);
          if (lua_isnil(to, -1)) lua_pop(to, 2);
          else lua_rawset(to, -3);
        }
        lua_pop(from, 1);
      }
      return;
    default: break;
  }
  lua_pushnil(to);
}

}  // namespace trot::behaviors::detail
