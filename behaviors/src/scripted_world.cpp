#include "trot/behaviors/scripted_world.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace trot::behaviors {
namespace {

[[noreturn]] void fail(const std::string& source, const YAML::Node& node, const std::string& what) {
  const int line = node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
  throw std::runtime_error(source + ":" + std::to_string(line) + ": " + what);
}

template <class T>
T as(const std::string& source, const YAML::Node& node, const std::string& key) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    fail(source, node, "field '" + key + "' has the wrong type");
  }
}

hal::TimeNs ns(double s) { return static_cast<hal::TimeNs>(s * 1e9); }

const char* const kStates[] = {"initial", "ready", "set", "playing", "finished", "standby"};

}  // namespace

ScriptedWorld::ScriptedWorld() {
  pose_.confidence = 1.0F;
  game_.state = GamePhaseState::Playing;
  input_ = {&frame_, &pose_, &ball_, &teamBall_, &mates_, &players_, &game_, &motion_, &identity_, PlayerRole::None};
}

void ScriptedWorld::loadFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  loadNode(root, path);
}

void ScriptedWorld::loadText(const std::string& yaml, const std::string& sourceName) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(sourceName + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  loadNode(root, sourceName);
}

void ScriptedWorld::loadNode(const YAML::Node& root, const std::string& path) {
  source_ = path;
  if (!root.IsMap()) fail(path, root, "a world file is a map (period_ms, kinematic, world, at, expect)");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key == "period_ms") periodS_ = as<double>(path, kv.second, key) / 1000.0;
    else if (key == "kinematic") kinematic_ = as<bool>(path, kv.second, key);
    else if (key == "world") apply(kv.second);
    else if (key == "at") {
      if (!kv.second.IsSequence()) fail(path, kv.second, "'at' is a list of {tick: N, ...}");
      for (const auto& change : kv.second) {
        if (!change["tick"]) fail(path, change, "an 'at' entry needs 'tick'");
        changes_.emplace_back(as<int>(path, change["tick"], "tick"), change);
      }
    } else if (key == "expect") expect_ = kv.second;
    else fail(path, kv.first, "unknown key '" + key + "' (period_ms, kinematic, world, at, expect)");
  }
}

void ScriptedWorld::apply(const YAML::Node& node) {
  const std::string& src = source_;
  if (!node.IsMap()) fail(src, node, "world values are a map");
  auto num = [&](const YAML::Node& map, const char* key, float& to) {
    if (map[key]) to = static_cast<float>(as<double>(src, map[key], key));
  };
  bool ballField = false;
  bool ballRobot = false;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (key == "tick") continue;
    if (key == "player") identity_.player = static_cast<std::uint8_t>(as<int>(src, v, key));
    else if (key == "team") identity_.team = static_cast<std::uint8_t>(as<int>(src, v, key));
    else if (key == "self") {
      num(v, "x", pose_.pose.x);
      num(v, "y", pose_.pose.y);
      num(v, "theta", pose_.pose.theta);
      num(v, "confidence", pose_.confidence);
      ballField = true;  // the ball's field position stays; its robot-frame view follows
    } else if (key == "ball") {
      if (v["seen"]) ball_.seenThisFrame = as<bool>(src, v["seen"], "ball.seen");
      if (v["fieldX"] || v["fieldY"]) ballField = true;
      if (v["x"] || v["y"]) ballRobot = true;
      num(v, "fieldX", ball_.fieldPosition.x);
      num(v, "fieldY", ball_.fieldPosition.y);
      num(v, "x", ball_.position.x);
      num(v, "y", ball_.position.y);
      num(v, "vx", ball_.velocity.x);
      num(v, "vy", ball_.velocity.y);
      num(v, "confidence", ball_.confidence);
      if (v["age"]) ball_.age = ns(as<double>(src, v["age"], "ball.age"));
      if (ball_.seenThisFrame && !v["confidence"] && ball_.confidence == 0.0F) ball_.confidence = 1.0F;
    } else if (key == "teamBall") {
      if (v["valid"]) teamBall_.valid = as<bool>(src, v["valid"], "teamBall.valid");
      num(v, "x", teamBall_.position.x);
      num(v, "y", teamBall_.position.y);
      num(v, "vx", teamBall_.velocity.x);
      num(v, "vy", teamBall_.velocity.y);
      num(v, "confidence", teamBall_.confidence);
      if (v["age"]) teamBall_.age = ns(as<double>(src, v["age"], "teamBall.age"));
    } else if (key == "teammates") {
      if (!v.IsSequence()) fail(src, v, "teammates is a list");
      mates_.mates.clear();
      for (const auto& m : v) {
        Teammate* t = mates_.mates.emplace();
        if (t == nullptr) fail(src, m, "at most 6 teammates");
        if (m["player"]) t->player = static_cast<std::uint8_t>(as<int>(src, m["player"], "player"));
        num(m, "x", t->pose.x);
        num(m, "y", t->pose.y);
        num(m, "theta", t->pose.theta);
        t->poseConfidence = 1.0F;
        num(m, "confidence", t->poseConfidence);
        num(m, "ballX", t->ball.x);
        num(m, "ballY", t->ball.y);
        num(m, "ballConfidence", t->ballConfidence);
        num(m, "ballDistance", t->ballDistanceMm);
        if (m["role"]) t->role = static_cast<std::uint8_t>(as<int>(src, m["role"], "role"));
        if (m["fallen"]) t->fallen = as<bool>(src, m["fallen"], "fallen");
        t->received = frame_.time;
      }
    } else if (key == "opponents") {
      if (!v.IsSequence()) fail(src, v, "opponents is a list");
      players_.players.clear();
      const bool weAreRed = game_.ourColour == 1;
      for (const auto& o : v) {
        PlayerPercept* p = players_.players.emplace();
        if (p == nullptr) fail(src, o, "at most 8 players");
        p->redTeam = !weAreRed;
        num(o, "distance", p->distanceMm);
        num(o, "bearing", p->bearing);
        p->confidence = 1.0F;
      }
    } else if (key == "game") {
      bool ownGoalGiven = false;
      for (const auto& g : v) {
        const std::string k = g.first.as<std::string>();
        const YAML::Node& gv = g.second;
        if (k == "state") {
          const std::string s = as<std::string>(src, gv, "game.state");
          bool found = false;
          for (std::size_t i = 0; i < std::size(kStates); ++i)
            if (s == kStates[i]) {
              game_.state = static_cast<GamePhaseState>(i);
              found = true;
            }
          if (!found) fail(src, gv, "game.state must be initial, ready, set, playing, finished or standby");
        } else if (k == "ourScore") game_.ourScore = static_cast<std::uint8_t>(as<int>(src, gv, k));
        else if (k == "theirScore") game_.theirScore = static_cast<std::uint8_t>(as<int>(src, gv, k));
        else if (k == "secsRemaining") game_.secsRemaining = static_cast<std::int16_t>(as<int>(src, gv, k));
        else if (k == "firstHalf") game_.firstHalf = as<bool>(src, gv, k);
        else if (k == "ourKickOff") game_.ourKickOff = as<bool>(src, gv, k);
        else if (k == "penalized") game_.penalized = as<bool>(src, gv, k);
        else if (k == "ourColour") {
          game_.ourColour = static_cast<std::uint8_t>(as<int>(src, gv, k));
          // A world that names only the colour defends by the Four-Legged League's rule.
          if (!ownGoalGiven) game_.ownGoalSign = game_.ourColour == 1 ? 1.0F : -1.0F;
        } else if (k == "ownGoal") {
          const auto goal = as<std::string>(src, gv, k);
          if (goal != "sky-blue" && goal != "yellow") fail(src, gv, "game.ownGoal must be sky-blue (at -x) or yellow (at +x)");
          game_.ownGoalSign = goal == "yellow" ? 1.0F : -1.0F;
          ownGoalGiven = true;
        } else fail(src, g.first, "unknown game field '" + k + "'");
      }
    } else {
      fail(src, kv.first, "unknown world key '" + key + "' (player, team, self, ball, teamBall, teammates, opponents, game)");
    }
  }
  if (ballRobot) deriveBall(false);
  else if (ballField) deriveBall(true);
}

// Keeps the ball's robot-frame and field-frame views consistent with self's pose.
void ScriptedWorld::deriveBall(bool fieldGiven) {
  const double c = std::cos(static_cast<double>(pose_.pose.theta));
  const double s = std::sin(static_cast<double>(pose_.pose.theta));
  if (fieldGiven) {
    const double dx = static_cast<double>(ball_.fieldPosition.x - pose_.pose.x);
    const double dy = static_cast<double>(ball_.fieldPosition.y - pose_.pose.y);
    ball_.position = {static_cast<float>(c * dx + s * dy), static_cast<float>(-s * dx + c * dy)};
  } else {
    const double x = static_cast<double>(ball_.position.x);
    const double y = static_cast<double>(ball_.position.y);
    ball_.fieldPosition = {static_cast<float>(static_cast<double>(pose_.pose.x) + c * x - s * y),
                           static_cast<float>(static_cast<double>(pose_.pose.y) + s * x + c * y)};
  }
}

void ScriptedWorld::beginTick(int n) {
  frame_.cycle = static_cast<std::uint64_t>(n);
  frame_.time = ns(periodS_ * n);
  frame_.frameTimestamp = frame_.time;
  for (const auto& [tick, change] : changes_)
    if (tick == n) apply(change);
  if (!ball_.seenThisFrame) ball_.age += ns(periodS_);
  for (Teammate& t : mates_.mates) t.received = frame_.time;
}

void ScriptedWorld::endTick(const Requests& r) {
  if (!kinematic_) return;
  if (r.motionSet && r.kind == MotionKind::Walk) {
    const double dt = periodS_;
    const double th = static_cast<double>(pose_.pose.theta);
    const double vx = static_cast<double>(r.walk.x);
    const double vy = static_cast<double>(r.walk.y);
    pose_.pose.x += static_cast<float>((std::cos(th) * vx - std::sin(th) * vy) * dt);
    pose_.pose.y += static_cast<float>((std::sin(th) * vx + std::cos(th) * vy) * dt);
    pose_.pose.theta = static_cast<float>(std::remainder(th + static_cast<double>(r.walk.theta) * dt, 2.0 * M_PI));
    motion_.kind = MotionKind::Walk;
  } else if (r.motionSet && r.kind == MotionKind::Keyframe) {
    if (motion_.kind != MotionKind::Keyframe || std::strcmp(motion_.motion.data(), r.motion.data()) != 0) keyframeLeftS_ = 1.0;
    motion_.kind = MotionKind::Keyframe;
    motion_.motion = r.motion;
  } else {
    motion_.kind = MotionKind::Stand;  // as LuaBehavior: a tick without a motion request stands
  }
  keyframeLeftS_ -= periodS_;
  motion_.motionFinished = motion_.kind != MotionKind::Keyframe || keyframeLeftS_ <= 0.0;
  deriveBall(true);
}

}  // namespace trot::behaviors
