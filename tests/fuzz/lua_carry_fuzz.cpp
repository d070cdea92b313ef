// Fuzzes the hot-reload hand-over (copyValue): the bytes are a little program that builds Lua
// values in one state (tables, shared and cyclic references, strings, numbers including NaN and
// huge ones, booleans), and the copy into a second, capped state must not crash, must keep the
// shape (entries, sharing) and may only fail with a Lua error inside its protected call.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <lua.hpp>
#include <map>

#include "behaviors/src/lua_internal.hpp"
#include "trot/behaviors/capped_allocator.hpp"

namespace {

struct Program {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t at = 0;
  bool done() const { return at >= size; }
  std::uint8_t byte() { return at < size ? data[at++] : 0; }
  template <class T>
  T raw() {
    T v{};
    for (std::size_t i = 0; i < sizeof v && at < size; ++i) reinterpret_cast<std::uint8_t*>(&v)[i] = data[at++];
    return v;
  }
};

// Runs the program on `L` (protected: a NaN key is a Lua error). Leaves the root table at 1.
int build(lua_State* L) {
  auto* p = static_cast<Program*>(lua_touserdata(L, 1));
  lua_settop(L, 0);
  lua_newtable(L);
  while (!p->done() && lua_gettop(L) < 200) {
    const int top = lua_gettop(L);
    switch (p->byte() % 8) {
      case 0:
        lua_newtable(L);
        break;
      case 1:
        lua_pushinteger(L, p->raw<lua_Integer>());
        break;
      case 2:
        lua_pushnumber(L, p->raw<double>());
        break;
      case 3: {
        const std::size_t n = p->byte() % 48;
        char text[48];
        for (std::size_t i = 0; i < n; ++i) text[i] = static_cast<char>(p->byte());
        lua_pushlstring(L, text, n);
        break;
      }
      case 4:
        lua_pushboolean(L, p->byte() & 1);
        break;
      case 5:
        lua_pushvalue(L, 1 + p->byte() % top);
        break;  // a second reference: sharing, cycles
      case 6: {
        // table[key] = value, from the top two values into a table below them
        if (top < 3) break;
        const int table = 1 + p->byte() % (top - 2);
        if (!lua_istable(L, table) || lua_isnil(L, -2)) break;
        lua_rawset(L, table);
        break;
      }
      default:
        lua_pop(L, top > 1 ? 1 : 0);
        break;
    }
  }
  lua_settop(L, 1);
  return 1;
}

bool plainEqual(lua_State* a, int ia, lua_State* b, int ib) {
  if (lua_type(a, ia) != lua_type(b, ib)) return false;
  switch (lua_type(a, ia)) {
    case LUA_TBOOLEAN:
      return lua_toboolean(a, ia) == lua_toboolean(b, ib);
    case LUA_TNUMBER: {
      if (lua_isinteger(a, ia) != lua_isinteger(b, ib)) return false;
      if (lua_isinteger(a, ia)) return lua_tointeger(a, ia) == lua_tointeger(b, ib);
      const lua_Number x = lua_tonumber(a, ia);
      const lua_Number y = lua_tonumber(b, ib);
      return std::memcmp(&x, &y, sizeof x) == 0;
    }
    case LUA_TSTRING: {
      std::size_t n = 0;
      std::size_t m = 0;
      const char* s = lua_tolstring(a, ia, &n);
      const char* t = lua_tolstring(b, ib, &m);
      return n == m && std::memcmp(s, t, n) == 0;
    }
    default:
      return lua_isnil(b, ib);
  }
}

// The same shape: equal plain values, and one copy for every original table (a bijection).
bool same(lua_State* a, int ia, lua_State* b, int ib, int depth, std::map<const void*, const void*>& pairs) {
  ia = lua_absindex(a, ia);
  ib = lua_absindex(b, ib);
  if (lua_type(a, ia) != LUA_TTABLE) return plainEqual(a, ia, b, ib);
  if (lua_type(b, ib) != LUA_TTABLE) return depth <= 0;
  const auto [it, fresh] = pairs.emplace(lua_topointer(a, ia), lua_topointer(b, ib));
  if (!fresh) return it->second == lua_topointer(b, ib);
  if (depth <= 0) return true;
  lua_pushnil(a);
  while (lua_next(a, ia) != 0) {
    const int kt = lua_type(a, -2);
    const int vt = lua_type(a, -1);
    const bool plain = (kt == LUA_TSTRING || kt == LUA_TNUMBER || kt == LUA_TBOOLEAN) &&
                       (vt == LUA_TSTRING || vt == LUA_TNUMBER || vt == LUA_TBOOLEAN || vt == LUA_TTABLE);
    if (plain) {
      trot::behaviors::detail::copyValue(a, -2, b, 1, 0);  // the key, pushed onto b (no table: seen unused)
      lua_rawget(b, ib);
      const bool ok = same(a, -1, b, -1, depth - 1, pairs);
      lua_pop(b, 1);
      if (!ok) {
        lua_pop(a, 2);
        return false;
      }
    }
    lua_pop(a, 1);
  }
  return true;
}

int copy(lua_State* to) {
  auto* from = static_cast<lua_State*>(lua_touserdata(to, 1));
  lua_newtable(to);
  trot::behaviors::detail::copyValue(from, 1, to, 8, lua_gettop(to));
  return 1;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  trot::behaviors::CappedAllocator fromHeap(1U << 20);
  trot::behaviors::CappedAllocator toHeap(256U << 10);
  lua_State* from = lua_newstate(&trot::behaviors::CappedAllocator::allocate, &fromHeap);
  lua_State* to = lua_newstate(&trot::behaviors::CappedAllocator::allocate, &toHeap);
  if (from == nullptr || to == nullptr) std::abort();
  Program program{data, size};
  lua_pushcfunction(from, build);
  lua_pushlightuserdata(from, &program);
  if (lua_pcall(from, 1, 1, 0) == LUA_OK) {
    lua_pushcfunction(to, copy);
    lua_pushlightuserdata(to, from);
    const int status = lua_pcall(to, 1, 1, 0);
    if (status == LUA_OK) {
      std::map<const void*, const void*> pairs;
      if (!same(from, -1, to, -1, 8, pairs)) std::abort();
    } else if (status != LUA_ERRMEM) {
      std::abort();  // the copy raises nothing but the heap cap
    }
  }
  lua_close(to);
  lua_close(from);
  return 0;
}
