// The trot.* functions a script calls to ask for things, and the sandbox they run in.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "lua_internal.hpp"

namespace trot::behaviors {

void TextLine::assign(std::string_view s) {
  length = static_cast<std::uint16_t>(std::min(s.size(), text.size()));
  std::memcpy(text.data(), s.data(), length);
}

void Requests::beginTick() {
  kind = MotionKind::Stand;
  walk = {};
  walkTo = false;
  walkTarget = {};
  motion = {};
  head = {};
  motionSet = false;
  headSet = false;
  teamSet = false;
  ledSet.reset();
  output.clear();
  logs.clear();
  droppedLines = 0;
}

namespace detail {
namespace {

// Walk limits of an ERS-7 class walk; walkTo never asks for more.
constexpr double kMaxForward = 300.0;  // mm/s
constexpr double kMaxSide = 200.0;
constexpr double kMaxTurn = 1.5;       // rad/s

Requests& req(lua_State* L) {
  Requests* r = engineOf(L)->currentRequests();
  if (r == nullptr) luaL_error(L, "requests are only possible during a tick");
  return *r;
}

double wrapAngle(double a) {
  while (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  while (a < -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

int apiWalk(lua_State* L) {
  Requests& r = req(L);
  r.kind = MotionKind::Walk;
  r.walk.x = static_cast<float>(std::clamp(luaL_checknumber(L, 1), -kMaxForward, kMaxForward));
  r.walk.y = static_cast<float>(std::clamp(luaL_optnumber(L, 2, 0.0), -kMaxSide, kMaxSide));
  r.walk.theta = static_cast<float>(std::clamp(luaL_optnumber(L, 3, 0.0), -kMaxTurn, kMaxTurn));
  r.walkTo = false;
  r.motionSet = true;
  return 0;
}

// Turns the team-frame target into a robot-frame velocity: face the target while far, take
// the target heading when near, and slow the translation while the heading error is large.
int apiWalkTo(lua_State* L) {
  Requests& r = req(L);
  const double tx = luaL_checknumber(L, 1);
  const double ty = luaL_checknumber(L, 2);
  const double ttheta = luaL_optnumber(L, 3, 0.0);
  const WorldInput* w = engineOf(L)->currentWorld();
  const Pose2 pose = (w != nullptr && w->pose != nullptr) ? teamFrameOf(*w).pose(w->pose->pose) : Pose2{};
  const double dx = tx - static_cast<double>(pose.x);
  const double dy = ty - static_cast<double>(pose.y);
  const double c = std::cos(static_cast<double>(pose.theta));
  const double s = std::sin(static_cast<double>(pose.theta));
  const double fx = c * dx + s * dy;
  const double fy = -s * dx + c * dy;
  const double dist = std::hypot(fx, fy);
  const double heading = dist > 400.0 ? std::atan2(fy, fx) : wrapAngle(ttheta - static_cast<double>(pose.theta));
  const double slow = std::clamp(1.0 - std::fabs(heading) / (std::numbers::pi / 2.0), 0.2, 1.0);
  const double gain = 2.0;  // 1/s: full speed from 150 mm away
  r.kind = MotionKind::Walk;
  r.walk.x = static_cast<float>(std::clamp(gain * fx * slow, -kMaxForward, kMaxForward));
  r.walk.y = static_cast<float>(std::clamp(gain * fy * slow, -kMaxSide, kMaxSide));
  r.walk.theta = static_cast<float>(std::clamp(2.0 * heading, -kMaxTurn, kMaxTurn));
  r.walkTo = true;
  r.walkTarget = {static_cast<float>(tx), static_cast<float>(ty), static_cast<float>(ttheta)};
  r.motionSet = true;
  lua_pushnumber(L, dist);
  return 1;
}

int apiStand(lua_State* L) {
  Requests& r = req(L);
  r.kind = MotionKind::Stand;
  r.walk = {};
  r.walkTo = false;
  r.motionSet = true;
  return 0;
}

int apiMotion(lua_State* L) {
  Requests& r = req(L);
  std::size_t n = 0;
  const char* name = luaL_checklstring(L, 1, &n);
  luaL_argcheck(L, n > 0 && n < kMotionNameLength, 1, "motion name must be 1..31 characters");
  r.kind = MotionKind::Keyframe;
  r.motion = {};
  std::memcpy(r.motion.data(), name, n);
  r.walk = {};
  r.walkTo = false;
  r.motionSet = true;
  return 0;
}

int apiHead(lua_State* L) {
  Requests& r = req(L);
  r.head = {};
  r.head.mode = HeadMode::Angles;
  r.head.pan = static_cast<float>(luaL_checknumber(L, 1));
  r.head.tilt = static_cast<float>(luaL_optnumber(L, 2, 0.0));
  r.head.nod = static_cast<float>(luaL_optnumber(L, 3, 0.0));
  r.headSet = true;
  return 0;
}

int apiLookAt(lua_State* L) {
  Requests& r = req(L);
  r.head = {};
  r.head.mode = HeadMode::LookAtRobotPoint;
  r.head.target = {static_cast<float>(luaL_checknumber(L, 1)), static_cast<float>(luaL_checknumber(L, 2))};
  r.headSet = true;
  return 0;
}

int apiHeadScan(lua_State* L) {
  Requests& r = req(L);
  const lua_Integer pattern = luaL_optinteger(L, 1, 0);
  luaL_argcheck(L, pattern >= 0 && pattern <= 255, 1, "scan pattern must be 0..255");
  r.head = {};
  r.head.mode = HeadMode::Scan;
  r.head.scanPattern = static_cast<std::uint8_t>(pattern);
  r.headSet = true;
  return 0;
}

constexpr std::array<const char*, 5> kRoleNames = {"none", "goalie", "attacker", "supporter", "defender"};

int apiTeam(lua_State* L) {
  Requests& r = req(L);
  luaL_checktype(L, 1, LUA_TTABLE);
  TeamMessageFields& t = r.team;
  lua_pushnil(L);
  while (lua_next(L, 1) != 0) {
    if (lua_type(L, -2) != LUA_TSTRING) luaL_error(L, "trot.team: field names must be strings");
    const std::string_view key = lua_tostring(L, -2);
    if (key == "role") {
      const std::string_view v = luaL_checkstring(L, -1);
      bool found = false;
      for (std::size_t i = 0; i < kRoleNames.size(); ++i)
        if (v == kRoleNames[i]) {
          t.role = static_cast<PlayerRole>(i);
          found = true;
        }
      if (!found) luaL_error(L, "trot.team: unknown role '%s' (goalie, attacker, supporter, defender, none)", lua_tostring(L, -1));
    } else if (key == "modifiedBallDistance") {
      t.modifiedBallDistanceMm = static_cast<float>(luaL_checknumber(L, -1));
    } else if (key == "chasing") {
      t.chasing = lua_toboolean(L, -1) != 0;
    } else if (key == "strategy" || key == "formationPosition" || key == "intention") {
      const lua_Integer v = luaL_checkinteger(L, -1);
      if (v < 0 || v > 255) luaL_error(L, "trot.team: %s must be 0..255", lua_tostring(L, -2));
      const auto b = static_cast<std::uint8_t>(v);
      if (key == "strategy") t.strategy = b;
      else if (key == "formationPosition") t.formationPosition = b;
      else t.intention = b;
    } else if (key == "kickX") {
      t.kickTarget.x = static_cast<float>(luaL_checknumber(L, -1));
    } else if (key == "kickY") {
      t.kickTarget.y = static_cast<float>(luaL_checknumber(L, -1));
    } else {
      luaL_error(L, "trot.team: unknown field '%s' (role, modifiedBallDistance, chasing, strategy, "
                    "formationPosition, intention, kickX, kickY)", lua_tostring(L, -2));
    }
    lua_pop(L, 1);
  }
  ++t.version;
  r.teamSet = true;
  return 0;
}

int apiLed(lua_State* L) {
  Requests& r = req(L);
  const lua_Integer i = luaL_checkinteger(L, 1);
  luaL_argcheck(L, i >= 1 && i <= static_cast<lua_Integer>(kLedCount), 1, "LED index must be 1..8");
  auto unit = [L](int arg) { return static_cast<float>(std::clamp(luaL_checknumber(L, arg), 0.0, 1.0)); };
  LedColor& c = r.leds.leds[static_cast<std::size_t>(i - 1)];
  c = {unit(2), unit(3), unit(4)};
  r.ledSet.set(static_cast<std::size_t>(i - 1));
  return 0;
}

// Joins the arguments like print does, into a fixed line.
void joinArgs(lua_State* L, TextLine& line) {
  const int n = lua_gettop(L);
  line.length = 0;
  for (int i = 1; i <= n; ++i) {
    std::size_t len = 0;
    const char* s = luaL_tolstring(L, i, &len);
    if (i > 1 && line.length < line.text.size()) line.text[line.length++] = '\t';
    const std::size_t room = line.text.size() - line.length;
    const std::size_t take = std::min(len, room);
    std::memcpy(line.text.data() + line.length, s, take);
    line.length = static_cast<std::uint16_t>(line.length + take);
    lua_pop(L, 1);
  }
}

int logAt(lua_State* L, std::uint8_t level) {
  Requests& r = req(L);
  TextLine* line = r.logs.emplace();
  if (line == nullptr) {
    ++r.droppedLines;
    return 0;
  }
  joinArgs(L, *line);
  line->level = level;
  return 0;
}
int apiLog(lua_State* L) { return logAt(L, 0); }
int apiWarn(lua_State* L) { return logAt(L, 1); }
int apiError(lua_State* L) { return logAt(L, 2); }

int apiTime(lua_State* L) {
  const WorldInput* w = engineOf(L)->currentWorld();
  const double t = (w != nullptr && w->frame != nullptr) ? static_cast<double>(w->frame->time) * 1e-9 : 0.0;
  lua_pushnumber(L, t);
  return 1;
}

int luaPrint(lua_State* L) {
  Requests* r = engineOf(L)->currentRequests();
  if (r == nullptr) return 0;  // top-level prints while loading go nowhere
  TextLine* line = r->output.emplace();
  if (line == nullptr) {
    ++r->droppedLines;
    return 0;
  }
  joinArgs(L, *line);
  return 0;
}

// math.random from the run's seeded Rng, with Lua's argument conventions.
int luaRandom(lua_State* L) {
  Rng& rng = engineOf(L)->rng();
  const int n = lua_gettop(L);
  if (n == 0) {
    lua_pushnumber(L, rng.uniform());
    return 1;
  }
  lua_Integer lo = 1;
  lua_Integer hi = 0;
  if (n == 1) {
    hi = luaL_checkinteger(L, 1);
  } else {
    lo = luaL_checkinteger(L, 1);
    hi = luaL_checkinteger(L, 2);
  }
  luaL_argcheck(L, lo <= hi, n, "interval is empty");
  const auto span = static_cast<std::uint64_t>(hi - lo) + 1U;
  lua_pushinteger(L, lo + static_cast<lua_Integer>(span == 0 ? rng.next() : rng.below(span)));
  return 1;
}

bool validModuleName(std::string_view name) {
  if (name.empty() || name.front() == '.' || name.back() == '.') return false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.';
    if (!ok || (c == '.' && name[i + 1] == '.')) return false;
  }
  return true;
}

// require, but only for text files inside the behaviour search folders: names are dotted
// identifiers (no "..", no absolute paths), so a script cannot reach outside. Every string lives
// on the Lua stack: a C++ object with a destructor here would leak when an error unwinds it.
int luaRequire(lua_State* L) {
  std::size_t n = 0;
  const char* cname = luaL_checklstring(L, 1, &n);
  lua_settop(L, 1);
  lua_getfield(L, LUA_REGISTRYINDEX, "trot.loaded");  // 2
  lua_getfield(L, 2, cname);
  if (!lua_isnil(L, -1)) return 1;
  lua_pop(L, 1);
  if (!validModuleName(std::string_view(cname, n)))
    return luaL_error(L, "require '%s': module names are dotted identifiers inside the behaviour folder", cname);
  luaL_gsub(L, cname, ".", "/");  // 3: the relative path without ".lua"
  luaL_Buffer tried;
  luaL_buffinit(L, &tried);  // may push a box: the paths are built above it
  const std::vector<std::string>& dirs = engineOf(L)->searchDirs();
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const char* path = lua_pushfstring(L, "%s/%s.lua", dirs[i].c_str(), lua_tostring(L, 3));
    if (FILE* f = std::fopen(path, "r")) {
      std::fclose(f);
      if (luaL_loadfilex(L, path, "t") != LUA_OK) return lua_error(L);
      lua_pushvalue(L, 1);
      lua_call(L, 1, 1);
      if (lua_isnil(L, -1)) {
        lua_pop(L, 1);
        lua_pushboolean(L, 1);
      }
      lua_pushvalue(L, -1);
      lua_setfield(L, 2, cname);
      return 1;
    }
    lua_pushfstring(L, "\n\tno file '%s'", path);
    lua_remove(L, -2);
    luaL_addvalue(&tried);
  }
  luaL_pushresult(&tried);
  return luaL_error(L, "module '%s' not found in the behaviour folder:%s", cname, lua_tostring(L, -1));
}

int strictIndex(lua_State* L) {
  return luaL_error(L, "'%s' is used before it is defined (undefined global)", luaL_tolstring(L, 2, nullptr));
}

constexpr ApiEntry kApi[] = {
    {"walk", apiWalk, "trot.walk(vx, vy=0, vtheta=0)",
     "Walk with this velocity in the robot frame: mm/s forward, mm/s left, rad/s turn. Clamped to 300, 200, 1.5."},
    {"walkTo", apiWalkTo, "dist = trot.walkTo(x, y, theta=0)",
     "Walk to a team-frame pose (mm, rad; own goal at -x): face the target while farther than 400 mm, then take its heading. Returns the distance left (mm)."},
    {"stand", apiStand, "trot.stand()", "Stand still (also what happens when a tick asks for no motion)."},
    {"motion", apiMotion, "trot.motion(name)",
     "Play a keyframe motion by name (1..31 characters), e.g. a shot chosen by shots.select()."},
    {"head", apiHead, "trot.head(pan, tilt=0, nod=0)", "Head joint angles in rad."},
    {"lookAt", apiLookAt, "trot.lookAt(x, y)", "Point the head at a ground point in the robot frame (mm)."},
    {"headScan", apiHeadScan, "trot.headScan(pattern=0)", "Run head scan pattern 0..255 (0: wide side-to-side ball search)."},
    {"team", apiTeam, "trot.team{role=, modifiedBallDistance=, chasing=, strategy=, formationPosition=, intention=, kickX=, kickY=}",
     "Set team message fields (TeamMessageFields); they persist until changed. kickX, kickY: team frame. Unknown fields are an error."},
    {"led", apiLed, "trot.led(index, r, g, b)", "Set LED 1..8 to a colour with components 0..1."},
    {"log", apiLog, "trot.log(...)", "Log a line (info) through the robot's log, like print's arguments."},
    {"warn", apiWarn, "trot.warn(...)", "Log a warning line."},
    {"error", apiError, "trot.error(...)", "Log an error line (does not raise)."},
    {"time", apiTime, "t = trot.time()", "The cycle's time in seconds (FrameInfo.time; never the wall clock)."},
};

// setmetatable without finalizers. A __gc runs when the collector gets to it: in the step
// between ticks or in lua_close on a reload, outside every tick and its instruction budget, so a
// looping finalizer would hang the cognition loop. (Lua marks an object for finalization only if
// its metatable has __gc when it is set, so adding the field later does nothing.)
int luaSetmetatable(lua_State* L) {
  if (lua_type(L, 2) == LUA_TTABLE) {
    lua_pushliteral(L, "__gc");
    const bool finalizer = lua_rawget(L, 2) != LUA_TNIL;
    lua_pop(L, 1);
    if (finalizer) {
      return luaL_error(L, "setmetatable: __gc finalizers are not allowed in behaviours (they would run outside the "
                           "tick's instruction budget)");
    }
  }
  lua_pushvalue(L, lua_upvalueindex(1));  // the base library's setmetatable
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 1);
  return 1;
}

}  // namespace

std::span<const ApiEntry> apiEntries() { return kApi; }

void installSandbox(lua_State* L) {
  // Only these libraries: no io, os, debug, package or coroutine (a coroutine would carry its
  // own hook settings past the budget).
  luaL_requiref(L, LUA_GNAME, luaopen_base, 1);
  luaL_requiref(L, LUA_TABLIBNAME, luaopen_table, 1);
  luaL_requiref(L, LUA_STRLIBNAME, luaopen_string, 1);
  luaL_requiref(L, LUA_MATHLIBNAME, luaopen_math, 1);
  luaL_requiref(L, LUA_UTF8LIBNAME, luaopen_utf8, 1);
  lua_settop(L, 0);
  installCappedLibrary(L);
  lua_pushglobaltable(L);
  for (const char* banned : {"dofile", "loadfile", "load", "loadstring", "collectgarbage", "rawset"}) {
    lua_pushnil(L);
    lua_setfield(L, -2, banned);
  }
  lua_getfield(L, -1, "setmetatable");
  lua_pushcclosure(L, luaSetmetatable, 1);
  lua_setfield(L, -2, "setmetatable");
  lua_pushcfunction(L, luaPrint);
  lua_setfield(L, -2, "print");
  lua_pushcfunction(L, luaRequire);
  lua_setfield(L, -2, "require");
  lua_getfield(L, -1, "string");
  lua_pushnil(L);
  lua_setfield(L, -2, "dump");
  lua_pop(L, 1);
  lua_getfield(L, -1, "math");
  lua_pushcfunction(L, luaRandom);
  lua_setfield(L, -2, "random");
  lua_pushnil(L);
  lua_setfield(L, -2, "randomseed");
  lua_pop(L, 1);
  lua_createtable(L, 0, static_cast<int>(std::size(kApi)));
  for (const ApiEntry& e : kApi) {
    lua_pushcfunction(L, e.fn);
    lua_setfield(L, -2, e.name);
  }
  installTrapApi(L);
  lua_setfield(L, -2, "trot");
  lua_pop(L, 1);
  lua_newtable(L);
  lua_setfield(L, LUA_REGISTRYINDEX, "trot.loaded");
}

void makeGlobalsStrict(lua_State* L) {
  lua_pushglobaltable(L);
  setMetatable(L, {{"__index", strictIndex}});
  lua_pop(L, 1);
}

}  // namespace detail
}  // namespace trot::behaviors
