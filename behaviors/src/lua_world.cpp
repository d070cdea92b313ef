// The read-only `world` table: raw tables the host refills each tick (no new tables, so no
// garbage), seen by scripts only through proxies whose writes are errors.
#include <array>
#include <cmath>

#include "lua_internal.hpp"

namespace trot::behaviors::detail {
namespace {

enum Ref : int {
  kRaw = 0, kSelf, kBall, kTeamBall, kGame, kMotion, kMates, kOpponents,
  kMateEntries,                                   // 6 entries
  kOpponentEntries = kMateEntries + 6,            // 8 entries
  kProxy = kOpponentEntries + 8,
  kPsd,
};
static_assert(kPsd < kWorldRefCount && kProxy == kWorldProxyRef);
constexpr int kMateCapacity = 6;
constexpr int kOpponentCapacity = 8;

int readOnly(lua_State* L) { return luaL_error(L, "world is read-only (tried to set '%s')", luaL_tolstring(L, 2, nullptr)); }

// pairs(proxy): the iterator holds the raw table as its upvalue and walks it with the proxy as
// its state, so the loop sees the raw table's contents but never the table itself (a script
// holding it could write the world).
int rawNext(lua_State* L) {
  lua_settop(L, 2);
  if (lua_next(L, lua_upvalueindex(1)) != 0) return 2;
  lua_pushnil(L);
  return 1;
}

int rawPairs(lua_State* L) {
  lua_pushvalue(L, lua_upvalueindex(1));  // the proxy's iterator, made with the proxy
  lua_pushvalue(L, 1);
  lua_pushnil(L);
  return 3;
}

int listCount(lua_State* L, int raw) {
  lua_getfield(L, raw, "n");
  const auto n = static_cast<int>(lua_tointeger(L, -1));
  lua_pop(L, 1);
  return n;
}

int listIndex(lua_State* L) {
  const int raw = lua_upvalueindex(1);
  if (lua_isinteger(L, 2)) {
    const lua_Integer k = lua_tointeger(L, 2);
    if (k >= 1 && k <= listCount(L, raw)) {
      lua_rawgeti(L, raw, k);
      return 1;
    }
    lua_pushnil(L);
    return 1;
  }
  if (lua_type(L, 2) == LUA_TSTRING && std::string_view(lua_tostring(L, 2)) == "n") {
    lua_pushinteger(L, listCount(L, raw));
    return 1;
  }
  lua_pushnil(L);
  return 1;
}

int listLen(lua_State* L) {
  lua_pushinteger(L, listCount(L, lua_upvalueindex(1)));
  return 1;
}

int listNext(lua_State* L) {
  const lua_Integer i = luaL_checkinteger(L, 2) + 1;
  lua_geti(L, 1, i);
  if (lua_isnil(L, -1)) return 1;
  lua_pushinteger(L, i);
  lua_insert(L, -2);
  return 2;
}

int listPairs(lua_State* L) {
  lua_pushcfunction(L, listNext);
  lua_pushvalue(L, 1);
  lua_pushinteger(L, 0);
  return 3;
}

// Pushes a proxy of the raw table at `raw` (absolute index).
void pushProxy(lua_State* L, int raw) {
  lua_pushvalue(L, raw);
  lua_pushcclosure(L, rawNext, 1);
  const int iterator = lua_gettop(L);
  lua_newtable(L);
  setMetatable(L, {{"__index", nullptr, raw}, {"__newindex", readOnly}, {"__pairs", rawPairs, iterator}}, "read-only");
  lua_remove(L, iterator);
}

// A list's proxy counts only the entries the host filled this tick (the raw table's n).
void pushListProxy(lua_State* L, int raw) {
  lua_newtable(L);
  setMetatable(L,
               {{"__index", listIndex, raw}, {"__len", listLen, raw}, {"__newindex", readOnly}, {"__pairs", listPairs}},
               "read-only");
}

// Creates a raw table, keeps a reference, and sets its proxy as field `name` of the raw table at
// `parentRaw` (0: none).
int child(lua_State* L, int refs[], int ref, int parentRaw, const char* name, bool list) {
  lua_newtable(L);
  const int raw = lua_gettop(L);
  if (list) {
    lua_pushinteger(L, 0);
    lua_setfield(L, raw, "n");
    pushListProxy(L, raw);
  } else {
    pushProxy(L, raw);
  }
  if (parentRaw != 0) lua_setfield(L, parentRaw, name);
  else lua_pop(L, 1);
  refs[ref] = luaL_ref(L, LUA_REGISTRYINDEX);  // pops the raw table
  return refs[ref];
}

void num(lua_State* L, const char* key, double v) {
  lua_pushnumber(L, v);
  lua_setfield(L, -2, key);
}
void flag(lua_State* L, const char* key, bool v) {
  lua_pushboolean(L, v ? 1 : 0);
  lua_setfield(L, -2, key);
}
void integer(lua_State* L, const char* key, lua_Integer v) {
  lua_pushinteger(L, v);
  lua_setfield(L, -2, key);
}
void text(lua_State* L, const char* key, const char* v) {
  lua_pushstring(L, v);
  lua_setfield(L, -2, key);
}
double seconds(hal::TimeNs ns) { return static_cast<double>(ns) * 1e-9; }
double f(float v) { return static_cast<double>(v); }

constexpr std::array<const char*, 6> kGameStates = {"initial", "ready", "set", "playing", "finished", "standby"};
constexpr std::array<const char*, 4> kMotionKinds = {"stand", "walk", "keyframe", "safe"};
constexpr std::array<const char*, 5> kRoles = {"none", "goalie", "attacker", "supporter", "defender"};

template <class Array, class Enum>
const char* nameOf(const Array& names, Enum e) {
  const auto i = static_cast<std::size_t>(e);
  return i < names.size() ? names[i] : "unknown";
}

constexpr WorldField kFields[] = {
    {"time", "number", "cycle time in s (FrameInfo.time)"},
    {"cycle", "integer", "cognition cycle counter"},
    {"role", "string", "own role as the script last set it with trot.team{role=}: goalie, attacker, supporter, defender, none"},
    {"self.x, self.y, self.theta", "number", "own pose in the team frame (mm, rad): x towards the goal the team attacks, own goal at -x"},
    {"self.confidence", "number", "pose confidence 0..1"},
    {"self.player, self.team", "integer", "player and team number"},
    {"ball.seen", "boolean", "seen in this frame"},
    {"ball.x, ball.y", "number", "own ball estimate in the robot frame (mm)"},
    {"ball.fieldX, ball.fieldY", "number", "own ball estimate in the team frame (mm)"},
    {"ball.vx, ball.vy", "number", "ball velocity, robot frame, mm per frame (BallModel.velocity)"},
    {"ball.distance, ball.bearing", "number", "mm and rad from the robot"},
    {"ball.age", "number", "s since last seen"},
    {"ball.confidence", "number", "0..1; 0 when nothing provides a ball model"},
    {"teamBall.valid", "boolean", "the team's fused ball is usable"},
    {"teamBall.x, teamBall.y, teamBall.vx, teamBall.vy", "number", "team frame, mm and mm per frame"},
    {"teamBall.age, teamBall.confidence, teamBall.contributors", "number", "s, 0..1, robots"},
    {"teammates[i]", "table", "#world.teammates entries: player, x, y, theta (team frame), confidence, ballX, ballY (team frame), ballConfidence, ballAge (s), age (s since received), role (string), ballDistance (mm), fallen"},
    {"opponents[i]", "table", "#world.opponents robots of the other colour seen this frame: x, y (robot frame, mm), distance, bearing, confidence"},
    {"game.state", "string", "initial, ready, set, playing, finished, standby"},
    {"game.firstHalf, game.ourKickOff, game.penalized, game.fromGameController", "boolean", "from GameState"},
    {"game.secsRemaining, game.secondaryTime, game.ourScore, game.theirScore, game.setPlay", "integer", "from GameState"},
    {"game.ourColour", "integer", "GameController colour code (0 blue, 1 red, 2 yellow, 3 black, ...): the uniform, not the side"},
    {"game.ownGoal", "string", "the goal the team defends now: sky-blue (at -x: team frame = field frame) or yellow (at +x: turned by pi)"},
    {"game.substitute, game.playingOnWhistle", "boolean", "a substitute stays out of play; playing on the referee's whistle before the GameController says so"},
    {"game.messageBudget, game.playersOnTeam", "integer", "team messages the team may still send this game; its players in play"},
    {"motion.kind, motion.name", "string", "what motion runs: stand, walk, keyframe, safe; keyframe name"},
    {"motion.finished", "boolean", "the keyframe motion has finished"},
    {"psd.chestMm, psd.headMm", "number", "chest and head distance sensors (DistanceData, mm); 0 without a reading"},
    {"psd.chestValid, psd.headValid", "boolean", "the sensor's reading is in its range"},
};

}  // namespace

std::span<const WorldField> worldFields() { return kFields; }

void createWorld(lua_State* L, int refs[], int capacity) {
  (void)capacity;
  lua_newtable(L);
  const int raw = lua_gettop(L);
  pushProxy(L, raw);
  refs[kProxy] = luaL_ref(L, LUA_REGISTRYINDEX);
  child(L, refs, kSelf, raw, "self", false);
  child(L, refs, kBall, raw, "ball", false);
  child(L, refs, kTeamBall, raw, "teamBall", false);
  child(L, refs, kGame, raw, "game", false);
  child(L, refs, kMotion, raw, "motion", false);
  child(L, refs, kPsd, raw, "psd", false);
  child(L, refs, kMates, raw, "teammates", true);
  child(L, refs, kOpponents, raw, "opponents", true);
  for (int i = 0; i < kMateCapacity + kOpponentCapacity; ++i) {
    const bool mate = i < kMateCapacity;
    lua_rawgeti(L, LUA_REGISTRYINDEX, refs[mate ? kMates : kOpponents]);
    const int list = lua_gettop(L);
    lua_newtable(L);
    pushProxy(L, lua_gettop(L));
    lua_rawseti(L, list, mate ? i + 1 : i - kMateCapacity + 1);
    refs[kMateEntries + i] = luaL_ref(L, LUA_REGISTRYINDEX);
    lua_pop(L, 1);
  }
  refs[kRaw] = luaL_ref(L, LUA_REGISTRYINDEX);
  lua_rawgeti(L, LUA_REGISTRYINDEX, refs[kProxy]);
}

void fillWorld(lua_State* L, const int refs[], const WorldInput& w) {
  const hal::TimeNs now = w.frame != nullptr ? w.frame->time : 0;
  // Everything on the field reaches the script in the team frame; robot-frame values as they are.
  const TeamFrame team = teamFrameOf(w);
  lua_rawgeti(L, LUA_REGISTRYINDEX, refs[kRaw]);
  num(L, "time", seconds(now));
  integer(L, "cycle", w.frame != nullptr ? static_cast<lua_Integer>(w.frame->cycle) : 0);
  text(L, "role", nameOf(kRoles, w.role));
  lua_pop(L, 1);

  lua_rawgeti(L, LUA_REGISTRYINDEX, refs[kSelf]);
  const RobotPose pose = w.pose != nullptr ? *w.pose : RobotPose{};
  const Pose2 self = team.pose(pose.pose);
  num(L, "x", f(self.x));
  num(L, "y", f(self.y));
  num(L, "theta", f(self.theta));
  num(L, "confidence", f(pose.confidence));
  integer(L, "player", w.identity != nullptr ? w.identity->player : 1);
  integer(L, "team", w.identity != nullptr ? w.identity->team : 1);
  lua_pop(L, 1);

  lua_rawgeti(L, LUA_REGISTRYINDEX, refs[kBall]);
  const BallModel ball = w.ball != nullptr ? *w.ball : BallModel{};
  flag(L, "seen", ball.seenThisFrame);
  num(L, "x", f(ball.position.x));
  num(L, "y", f(ball.position.y));
  const Vec2 ballOnField = team.point(ball.fieldPosition);
  num(L, "fieldX", f(ballOnField.x));
  num(L, "fieldY", f(ballOnField.y));
  num(L, "vx", f(ball.velocity.x));
  num(L, "vy", f(ball.velocity.y));
  num(L, "distance", std::hypot(f(ball.position.x), f(ball.position.y)));
  num(L, "bearing", std::atan2(f(ball.position.y), f(ball.position.x)));
  num(L, "age", w.ball != nullptr ? seconds(ball.age) : 1e9);
  num(L, "confidence", f(ball.confidence));
  lua_pop(L, 1);

  lua_rawgeti(L, LUA_REGISTRYINDEX, refs[kTeamBall]);
  const TeamBall tb = w.teamBall != nullptr ? *w.teamBall : TeamBall{};
  flag(L, "valid", tb.valid);
  const Vec2 teamBallPosition = team.point(tb.position);
  const Vec2 teamBallVelocity = team.vector(tb.velocity);
  num(L, "x", f(teamBallPosition.x));
  num(L, "y", f(teamBallPosition.y));
  num(L, "vx", f(teamBallVelocity.x));
  num(L, "vy", f(teamBallVelocity.y));
  num(L, "age", w.teamBall != nullptr ? seconds(tb.age) : 1e9);
  num(L, "confidence", f(tb.confidence));
  integer(L, "contributors", tb.contributors);
  lua_pop(L, 1);

  lua_rawgeti(L, LUA_REGISTRYINDEX, refs[kGame]);
  const GameState g = w.game != nullptr ? *w.game : GameState{};
  text(L, "state", nameOf(kGameStates, g.state));
  flag(L, "firstHalf", g.firstHalf);
  flag(L, "ourKickOff", g.ourKickOff);
  flag(L, "penalized", g.penalized);
  flag(L, "fromGameController", g.fromGameController);
  integer(L, "setPlay", g.setPlay);
  integer(L, "secsRemaining", g.secsRemaining);
  integer(L, "secondaryTime", g.secondaryTime);
  integer(L, "ourScore", g.ourScore);
  integer(L, "theirScore", g.theirScore);
  integer(L, "ourColour", g.ourColour);
  text(L, "ownGoal", g.ownGoalSign > 0.0F ? "yellow" : "sky-blue");
  flag(L, "substitute", g.substitute);
  flag(L, "playingOnWhistle", g.playingOnWhistle);
  integer(L, "messageBudget", g.messageBudget);
  integer(L, "playersOnTeam", g.playersOnTeam);
  lua_pop(L, 1);

  lua_rawgeti(L, LUA_REGISTRYINDEX, refs[kMotion]);
  const MotionInfo m = w.motion != nullptr ? *w.motion : MotionInfo{};
  text(L, "kind", nameOf(kMotionKinds, m.kind));
  text(L, "name", m.motion.data());
  flag(L, "finished", m.motionFinished);
  lua_pop(L, 1);

  lua_rawgeti(L, LUA_REGISTRYINDEX, refs[kPsd]);
  const DistanceData d = w.distance != nullptr ? *w.distance : DistanceData{};
  num(L, "chestMm", f(d.chestMm));
  num(L, "headMm", f(d.headMm));
  flag(L, "chestValid", d.chestValid);
  flag(L, "headValid", d.headValid);
  lua_pop(L, 1);

  int mates = 0;
  if (w.mates != nullptr) {
    for (const Teammate& t : w.mates->mates) {
      if (mates == kMateCapacity) break;
      lua_rawgeti(L, LUA_REGISTRYINDEX, refs[kMateEntries + mates]);
      integer(L, "player", t.player);
      const Pose2 matePose = team.pose(t.pose);
      const Vec2 mateBall = team.point(t.ball);
      num(L, "x", f(matePose.x));
      num(L, "y", f(matePose.y));
      num(L, "theta", f(matePose.theta));
      num(L, "confidence", f(t.poseConfidence));
      num(L, "ballX", f(mateBall.x));
      num(L, "ballY", f(mateBall.y));
      num(L, "ballConfidence", f(t.ballConfidence));
      num(L, "ballAge", seconds(t.ballAge));
      num(L, "age", seconds(now - t.received));
      text(L, "role", nameOf(kRoles, t.role));
      num(L, "ballDistance", f(t.ballDistanceMm));
      flag(L, "fallen", t.fallen);
      lua_pop(L, 1);
      ++mates;
    }
  }
  lua_rawgeti(L, LUA_REGISTRYINDEX, refs[kMates]);
  integer(L, "n", mates);
  lua_pop(L, 1);

  int opponents = 0;
  if (w.players != nullptr) {
    const bool weAreRed = w.game != nullptr && w.game->ourColour == 1;
    for (const PlayerPercept& p : w.players->players) {
      if (p.redTeam == weAreRed) continue;
      if (opponents == kOpponentCapacity) break;
      lua_rawgeti(L, LUA_REGISTRYINDEX, refs[kOpponentEntries + opponents]);
      num(L, "x", f(p.distanceMm) * std::cos(f(p.bearing)));
      num(L, "y", f(p.distanceMm) * std::sin(f(p.bearing)));
      num(L, "distance", f(p.distanceMm));
      num(L, "bearing", f(p.bearing));
      num(L, "confidence", f(p.confidence));
      lua_pop(L, 1);
      ++opponents;
    }
  }
  lua_rawgeti(L, LUA_REGISTRYINDEX, refs[kOpponents]);
  integer(L, "n", opponents);
  lua_pop(L, 1);
}

}  // namespace trot::behaviors::detail
