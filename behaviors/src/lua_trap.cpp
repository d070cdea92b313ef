// trot.trap.*: the trap in play (trap_play.hpp) as the receive skill sees it. No call allocates:
// the learner and its tables exist from start-up, and the strings returned are Lua's interned
// short strings.
#include "lua_internal.hpp"
#include "trot/behaviors/trap_play.hpp"

namespace trot::behaviors::detail {
namespace {

const TrapPlaySettings& settingsOf(lua_State* L) {
  static const TrapPlaySettings kDefaults{};
  const TrapPlay* t = engineOf(L)->trap();
  return t != nullptr ? t->settings() : kDefaults;
}

int apiTrapDecide(lua_State* L) {
  const double x = luaL_checknumber(L, 1);
  const double dx = luaL_checknumber(L, 2);
  const TrapPlay* t = engineOf(L)->trap();
  if (t == nullptr || !t->learned()) {
    lua_pushnil(L);
    return 1;
  }
  lua_pushstring(L, learning::trapActionName(t->decide(x, dx)));
  return 1;
}

int apiTrapTiming(lua_State* L) {
  const TrapPlay* t = engineOf(L)->trap();
  lua_pushstring(L, t != nullptr ? t->timing() : "hand");
  return 1;
}

int apiTrapInPlay(lua_State* L) {
  lua_pushboolean(L, settingsOf(L).inPlay ? 1 : 0);
  return 1;
}

int apiTrapCatchTime(lua_State* L) {
  lua_pushnumber(L, settingsOf(L).catchTimeS);
  return 1;
}

int apiTrapHeldMm(lua_State* L) {
  lua_pushnumber(L, settingsOf(L).heldMm);
  return 1;
}

int apiTrapArrivalSpeed(lua_State* L) {
  lua_pushnumber(L, settingsOf(L).arrivalSpeedMmS);
  return 1;
}

constexpr ApiEntry kTrapApi[] = {
    {"decide", apiTrapDecide, "a = trot.trap.decide(x, dx)",
     "The learned trap's greedy decision for a ball x mm away (0..2000) coming dx mm nearer per 40 ms (negative: "
     "approaching, -200..200): \"trap\" or \"ready\"; nil when no weights are loaded (the hand-timed trap)."},
    {"timing", apiTrapTiming, "s = trot.trap.timing()",
     "\"learned\" when behavior.trap.timing is learned and the weights loaded, else \"hand\"."},
    {"inPlay", apiTrapInPlay, "b = trot.trap.inPlay()",
     "behavior.trap.in_play: the team receives balls rolling at it with skills.receive."},
    {"catchTime", apiTrapCatchTime, "s = trot.trap.catchTime()",
     "behavior.trap.catch_time_s: the hand-timed trap starts when the ball is due in less than this."},
    {"heldMm", apiTrapHeldMm, "mm = trot.trap.heldMm()",
     "behavior.trap.held_mm: after the pre-judgment the ball is held when world.psd.chestMm is at most this."},
    {"arrivalSpeed", apiTrapArrivalSpeed, "v = trot.trap.arrivalSpeed()",
     "behavior.trap.arrival_speed_mm_s: a ball rolling at the robot faster than this (mm/s) is worth receiving."},
};

}  // namespace

std::span<const ApiEntry> trapApiEntries() { return kTrapApi; }

void installTrapApi(lua_State* L) {
  lua_createtable(L, 0, static_cast<int>(std::size(kTrapApi)));
  for (const ApiEntry& e : kTrapApi) {
    lua_pushcfunction(L, e.fn);
    lua_setfield(L, -2, e.name);
  }
  lua_setfield(L, -2, "trap");
}

}  // namespace trot::behaviors::detail
