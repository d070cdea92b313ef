// Library functions whose work happens in C, out of the instruction hook's reach, bounded: the
// hook counts Lua instructions only, so `string.rep("", 1e17)` or a sort of 100,000 strings
// would run the tick past every budget. Each replacement checks sizes before it works and the
// tick's wall-clock budget while it works (LuaEngine::checkBudget); a C function that only ever
// does bounded work (no loop over a count the script chooses) keeps Lua's own implementation.
#include <cmath>
#include <cstring>

#include "lua_internal.hpp"

namespace trot::behaviors::detail {
namespace {

constexpr lua_Integer kCheckEvery = 1024;  // loop steps between two looks at the clock
// Worst-case matcher steps a pattern call may cost (see patternCost): about 10-30 ms of the
// matcher at its worst, within a tick's budget.
constexpr double kPatternSteps = 1e7;
// table.sort keeps Lua's quicksort for lists this short, or with a Lua comparator (hooked).
constexpr lua_Integer kSortDirect = 1024;

void budgetStep(lua_State* L, lua_Integer step) {
  if (step % kCheckEvery == 0) engineOf(L)->checkBudget(L);
}

// Calls the library's own function (upvalue 1) with this call's arguments.
int original(lua_State* L) {
  const int n = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, n, LUA_MULTRET);
  return lua_gettop(L);
}

// string.rep: an empty piece repeated 1e17 times loops 1e17 times for an empty result, and a
// result past the heap cap is refused before any copying.
int cappedRep(lua_State* L) {
  std::size_t l = 0;
  std::size_t lsep = 0;
  luaL_checklstring(L, 1, &l);
  const lua_Integer n = luaL_checkinteger(L, 2);
  luaL_optlstring(L, 3, "", &lsep);
  if (n > 0 && l + lsep == 0) {
    lua_pushliteral(L, "");
    return 1;
  }
  if (n > 0) {
    const double bytes =
        static_cast<double>(l) * static_cast<double>(n) + static_cast<double>(lsep) * static_cast<double>(n - 1);
    const auto cap = static_cast<double>(engineOf(L)->limits().memoryBytes);
    if (bytes > cap)
      return luaL_error(L, "string.rep: a result of %f bytes is over the Lua heap cap (%I bytes)", bytes,
                        static_cast<lua_Integer>(cap));
  }
  return original(L);
}

// The matcher's worst case: every quantified item (*, +, -) may try each position of the
// subject for each choice of the items before it, and an unanchored search tries every start.
// Patterns with no special characters are a plain search.
double patternCost(std::size_t subject, const char* p, std::size_t lp, bool anchorable) {
  const double n = static_cast<double>(subject) + 1.0;
  double cost = 1.0;
  std::size_t i = 0;
  if (anchorable && lp > 0 && p[0] == '^')
    ++i;
  else
    cost = n;
  bool item = false;
  while (i < lp) {
    const char c = p[i];
    if ((c == '*' || c == '+' || c == '-') && item) {
      cost *= n;
      item = false;
      ++i;
      continue;
    }
    if (c == '?' && item) {
      cost *= 2.0;
      item = false;
      ++i;
      continue;
    }
    item = true;
    if (c == '%' && i + 1 < lp) {
      const char k = p[i + 1];
      i += 2;
      if (k == 'b') {
        i += 2;
        item = false;
      } else if (k == 'f') {
        item = false;
      } else if (k >= '0' && k <= '9') {
        cost *= n;  // a back reference compares up to the subject's length
        item = false;
      }
      continue;
    }
    if (c == '[') {
      ++i;
      if (i < lp && p[i] == '^') ++i;
      do {
        if (i < lp && p[i] == '%') ++i;
        ++i;
      } while (i < lp && p[i] != ']');
      ++i;
      continue;
    }
    if (c == '(' || c == ')') item = false;
    ++i;
  }
  return cost;
}

bool hasSpecials(const char* p, std::size_t lp) {
  for (std::size_t i = 0; i < lp; ++i)
    if (std::strchr("^$*+?.([%-", p[i]) != nullptr && p[i] != '\0') return true;
  return false;
}

// find, match, gmatch and gsub: subject at 1, pattern at 2.
void checkPattern(lua_State* L, const char* name, bool plainArgument) {
  std::size_t ls = 0;
  std::size_t lp = 0;
  luaL_checklstring(L, 1, &ls);
  const char* p = luaL_checklstring(L, 2, &lp);
  const bool plain = plainArgument && lua_toboolean(L, 4) != 0;
  if (plain || !hasSpecials(p, lp)) return;
  const double cost = patternCost(ls, p, lp, true);
  if (cost > kPatternSteps) {
    luaL_error(L,
               "%s: pattern '%s' on a subject of %I bytes may backtrack for about %f steps, more than a tick "
               "allows (%I): fewer repetition items or a shorter subject",
               name, lp > 40 ? "(too long to show)" : p, static_cast<lua_Integer>(ls), cost,
               static_cast<lua_Integer>(kPatternSteps));
  }
}

int cappedFind(lua_State* L) {
  checkPattern(L, "string.find", true);
  return original(L);
}
int cappedMatch(lua_State* L) {
  checkPattern(L, "string.match", false);
  return original(L);
}
int cappedGmatch(lua_State* L) {
  checkPattern(L, "string.gmatch", false);
  return original(L);
}
int cappedGsub(lua_State* L) {
  checkPattern(L, "string.gsub", false);
  return original(L);
}

void checkTable(lua_State* L, int arg) {
  if (lua_type(L, arg) != LUA_TTABLE) luaL_typeerror(L, arg, "table");
}

// table.move(a1, f, e, t [, a2]), with the reference manual's semantics.
int cappedMove(lua_State* L) {
  checkTable(L, 1);
  const lua_Integer f = luaL_checkinteger(L, 2);
  const lua_Integer e = luaL_checkinteger(L, 3);
  const lua_Integer t = luaL_checkinteger(L, 4);
  const int tt = lua_isnoneornil(L, 5) ? 1 : 5;
  checkTable(L, tt);
  if (e >= f) {
    luaL_argcheck(L, f > 0 || e < LUA_MAXINTEGER + f, 3, "too many elements to move");
    const lua_Integer n = e - f;
    luaL_argcheck(L, t <= LUA_MAXINTEGER - n, 4, "destination wrap around");
    const bool forward = t > e || t <= f || (tt != 1 && lua_compare(L, 1, tt, LUA_OPEQ) == 0);
    for (lua_Integer i = 0; i <= n; ++i) {
      budgetStep(L, i);
      const lua_Integer k = forward ? i : n - i;
      lua_geti(L, 1, f + k);
      lua_seti(L, tt, t + k);
    }
  }
  lua_pushvalue(L, tt);
  return 1;
}

// table.insert(t, [pos,] v): the shift walks #t, which a __len metamethod chooses.
int cappedInsert(lua_State* L) {
  checkTable(L, 1);
  const lua_Integer e = luaL_len(L, 1) + 1;  // first empty slot
  lua_Integer pos = e;
  switch (lua_gettop(L)) {
    case 2:
      break;
    case 3: {
      pos = luaL_checkinteger(L, 2);
      luaL_argcheck(L, static_cast<lua_Unsigned>(pos) - 1U < static_cast<lua_Unsigned>(e), 2, "position out of bounds");
      for (lua_Integer i = e; i > pos; --i) {
        budgetStep(L, e - i);
        lua_geti(L, 1, i - 1);
        lua_seti(L, 1, i);
      }
      break;
    }
    default:
      return luaL_error(L, "wrong number of arguments to 'insert'");
  }
  lua_seti(L, 1, pos);
  return 0;
}

// table.remove(t [, pos]).
int cappedRemove(lua_State* L) {
  checkTable(L, 1);
  const lua_Integer size = luaL_len(L, 1);
  lua_Integer pos = luaL_optinteger(L, 2, size);
  if (pos != size)
    luaL_argcheck(L, static_cast<lua_Unsigned>(pos) - 1U <= static_cast<lua_Unsigned>(size), 2,
                  "position out of bounds");
  lua_geti(L, 1, pos);
  for (; pos < size; ++pos) {
    budgetStep(L, pos);
    lua_geti(L, 1, pos + 1);
    lua_seti(L, 1, pos);
  }
  lua_pushnil(L);
  lua_seti(L, 1, pos);
  return 1;
}

// Heap sort over t[1..n] (n log n comparisons whatever the order), looking at the clock as it
// compares. The comparator, if any, is at 2.
struct Sorter {
  lua_State* L;
  bool comparator;
  lua_Integer compares = 0;
  bool less(int a, int b) {
    budgetStep(L, ++compares);
    a = lua_absindex(L, a);
    b = lua_absindex(L, b);
    if (!comparator) return lua_compare(L, a, b, LUA_OPLT) != 0;
    lua_pushvalue(L, 2);
    lua_pushvalue(L, a);
    lua_pushvalue(L, b);
    lua_call(L, 2, 1);
    const bool r = lua_toboolean(L, -1) != 0;
    lua_pop(L, 1);
    return r;
  }
  // Sinks t[root] into the heap t[root..end].
  void sift(lua_Integer root, lua_Integer end) {
    lua_geti(L, 1, root);
    for (lua_Integer child = 2 * root; child <= end; child = 2 * root) {
      lua_geti(L, 1, child);
      if (child < end) {
        lua_geti(L, 1, child + 1);
        if (less(-2, -1)) {
          lua_remove(L, -2);
          ++child;
        } else {
          lua_pop(L, 1);
        }
      }
      if (!less(-2, -1)) {
        lua_pop(L, 1);
        break;
      }
      lua_seti(L, 1, root);  // the larger child moves up
      root = child;
    }
    lua_seti(L, 1, root);
  }
  void sort(lua_Integer n) {
    for (lua_Integer start = n / 2; start >= 1; --start) sift(start, n);
    for (lua_Integer end = n; end > 1; --end) {
      lua_geti(L, 1, 1);
      lua_geti(L, 1, end);
      lua_seti(L, 1, 1);
      lua_seti(L, 1, end);
      sift(1, end - 1);
    }
  }
};

int cappedSort(lua_State* L) {
  checkTable(L, 1);
  const lua_Integer n = luaL_len(L, 1);
  const bool luaComparator = lua_type(L, 2) == LUA_TFUNCTION && lua_iscfunction(L, 2) == 0;
  if (n <= kSortDirect || luaComparator) return original(L);
  luaL_argcheck(L, n < INT32_MAX, 1, "array too big");
  if (!lua_isnoneornil(L, 2)) luaL_checktype(L, 2, LUA_TFUNCTION);
  lua_settop(L, 2);
  luaL_checkstack(L, 10, "table.sort");
  Sorter{L, !lua_isnil(L, 2)}.sort(n);
  return 0;
}

struct Capped {
  const char* name;
  lua_CFunction fn;
};

void replace(lua_State* L, const char* library, std::initializer_list<Capped> functions) {
  lua_getglobal(L, library);
  for (const Capped& c : functions) {
    lua_getfield(L, -1, c.name);
    lua_pushcclosure(L, c.fn, 1);  // the library's own function as upvalue 1
    lua_setfield(L, -2, c.name);
  }
  lua_pop(L, 1);
}

}  // namespace

void installCappedLibrary(lua_State* L) {
  replace(L, "string",
          {{"rep", cappedRep},
           {"find", cappedFind},
           {"match", cappedMatch},
           {"gmatch", cappedGmatch},
           {"gsub", cappedGsub}});
  replace(L, "table", {{"move", cappedMove}, {"insert", cappedInsert}, {"remove", cappedRemove}, {"sort", cappedSort}});
}

}  // namespace trot::behaviors::detail
