// The one way the host builds the metatables it sets: the world's read-only proxies and the
// strict globals.
#include "lua_internal.hpp"

namespace trot::behaviors::detail {

void setMetatable(lua_State* L, std::initializer_list<MetaField> fields, const char* lock) {
  lua_createtable(L, 0, static_cast<int>(fields.size()) + (lock != nullptr ? 1 : 0));
  for (const MetaField& f : fields) {
    if (f.fn == nullptr) {
      lua_pushvalue(L, f.upvalue);
    } else if (f.upvalue != 0) {
      lua_pushvalue(L, f.upvalue);
      lua_pushcclosure(L, f.fn, 1);
    } else {
      lua_pushcfunction(L, f.fn);
    }
    lua_setfield(L, -2, f.name);
  }
  if (lock != nullptr) {
    lua_pushstring(L, lock);
    lua_setfield(L, -2, "__metatable");
  }
  lua_setmetatable(L, -2);
}

}  // namespace trot::behaviors::detail
