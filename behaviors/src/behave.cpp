#include "trot/behaviors/behave.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "trot/behaviors/lua_behavior.hpp"
#include "trot/behaviors/scripted_world.hpp"

namespace trot::behaviors {
namespace {

using json = nlohmann::ordered_json;

double r3(float v) { return std::round(static_cast<double>(v) * 1000.0) / 1000.0; }

json yamlToJson(const YAML::Node& node) {
  if (node.IsMap()) {
    json j = json::object();
    for (const auto& kv : node) j[kv.first.as<std::string>()] = yamlToJson(kv.second);
    return j;
  }
  if (node.IsSequence()) {
    json j = json::array();
    for (const auto& v : node) j.push_back(yamlToJson(v));
    return j;
  }
  if (node.IsNull()) return nullptr;
  const std::string s = node.as<std::string>();
  if (node.Tag() == "!") return s;  // quoted: a string
  long long i = 0;
  double d = 0.0;
  bool b = false;
  if (YAML::convert<long long>::decode(node, i)) return i;
  if (YAML::convert<double>::decode(node, d)) return d;
  if (YAML::convert<bool>::decode(node, b)) return b;
  return s;
}

std::optional<std::string> match(const json& want, const json& got, const std::string& path) {
  auto fail = [&](const std::string& why) {
    return std::optional<std::string>(path + ": " + why + " (expected " + want.dump() + ", got " + got.dump() + ")");
  };
  if (want.is_object() && want.size() == 1) {
    const auto& [op, v] = *want.items().begin();
    if (op == "gt" || op == "lt" || op == "abs_lt" || op == "ne" || op == "contains") {
      if (op == "ne") return got != v ? std::nullopt : fail("equal");
      if (op == "contains") {
        if (got.is_string() && got.get<std::string>().find(v.get<std::string>()) != std::string::npos) return std::nullopt;
        if (got.is_array())
          for (const auto& e : got)
            if (e == v) return std::nullopt;
        return fail("does not contain");
      }
      if (!got.is_number()) return fail("not a number");
      const double g = got.get<double>();
      const double w = v.get<double>();
      const bool ok = op == "gt" ? g > w : op == "lt" ? g < w : std::fabs(g) < w;
      return ok ? std::nullopt : fail("comparison " + op + " failed");
    }
  }
  if (want.is_object()) {
    if (!got.is_object()) return fail("not an object");
    for (const auto& [k, v] : want.items()) {
      if (!got.contains(k)) return fail("missing '" + k + "'");
      if (auto m = match(v, got[k], path + "." + k)) return m;
    }
    return std::nullopt;
  }
  if (want.is_number() && got.is_number())
    return std::fabs(want.get<double>() - got.get<double>()) <= 1e-6 ? std::nullopt : fail("differs");
  return want == got ? std::nullopt : fail("differs");
}

// Entries with `some: true` need only one matching tick in their range; `satisfied` counts them.
std::optional<std::string> checkTick(const YAML::Node& expect, int tick, const json& line, std::vector<bool>& satisfied) {
  if (!expect) return std::nullopt;
  satisfied.resize(expect.size(), false);
  std::size_t index = 0;
  for (const auto& e : expect) {
    const std::size_t k = index++;
    int from = 0;
    int to = -1;
    if (e["tick"]) from = to = e["tick"].as<int>();
    if (e["ticks"]) {
      from = e["ticks"][0].as<int>();
      to = e["ticks"][1].as<int>();
    }
    if (tick < from || tick > to) continue;
    json want = yamlToJson(e);
    want.erase("tick");
    want.erase("ticks");
    const bool some = want.value("some", false);
    want.erase("some");
    const auto m = match(want, line, "tick " + std::to_string(tick));
    if (some) {
      if (!m) satisfied[k] = true;
      continue;
    }
    if (m) return m;
    satisfied[k] = true;
  }
  return std::nullopt;
}

// Entries never satisfied by the end of the run.
std::optional<std::string> unsatisfied(const YAML::Node& expect, const std::vector<bool>& satisfied) {
  if (!expect) return std::nullopt;
  std::size_t k = 0;
  for (const auto& e : expect) {
    if (k >= satisfied.size() || !satisfied[k]) return "expectation " + std::to_string(k + 1) + " never matched: " + yamlToJson(e).dump();
    ++k;
  }
  return std::nullopt;
}

const char* kindName(MotionKind k) {
  switch (k) {
    case MotionKind::Stand: return "stand";
    case MotionKind::Walk: return "walk";
    case MotionKind::Keyframe: return "keyframe";
    case MotionKind::SafeStance: return "safe";
  }
  return "?";
}

}  // namespace

json requestsJson(const Requests& r) {
  json j = json::object();
  if (r.motionSet) {
    json m = {{"kind", kindName(r.kind)}};
    if (r.kind == MotionKind::Walk) {
      m["vx"] = r3(r.walk.x);
      m["vy"] = r3(r.walk.y);
      m["vtheta"] = r3(r.walk.theta);
      if (r.walkTo) m["target"] = {r3(r.walkTarget.x), r3(r.walkTarget.y), r3(r.walkTarget.theta)};
    }
    if (r.kind == MotionKind::Keyframe) m["name"] = r.motion.data();
    j["motion"] = m;
  }
  if (r.headSet) {
    switch (r.head.mode) {
      case HeadMode::Angles: j["head"] = {{"mode", "angles"}, {"pan", r3(r.head.pan)}, {"tilt", r3(r.head.tilt)}, {"nod", r3(r.head.nod)}}; break;
      case HeadMode::LookAtRobotPoint: j["head"] = {{"mode", "look_at"}, {"x", r3(r.head.target.x)}, {"y", r3(r.head.target.y)}}; break;
      case HeadMode::Scan: j["head"] = {{"mode", "scan"}, {"pattern", r.head.scanPattern}}; break;
    }
  }
  if (r.teamSet) {
    static constexpr const char* kRoles[] = {"none", "goalie", "attacker", "supporter", "defender"};
    const auto role = static_cast<std::size_t>(r.team.role);
    j["team"] = {{"role", role < std::size(kRoles) ? kRoles[role] : "?"},
                 {"modifiedBallDistance", r3(r.team.modifiedBallDistanceMm)},
                 {"chasing", r.team.chasing},
                 {"strategy", r.team.strategy},
                 {"formationPosition", r.team.formationPosition},
                 {"intention", r.team.intention},
                 {"kickX", r3(r.team.kickTarget.x)},
                 {"kickY", r3(r.team.kickTarget.y)}};
  }
  if (r.ledSet.any()) {
    json leds = json::object();
    for (std::size_t i = 0; i < kLedCount; ++i)
      if (r.ledSet.test(i)) leds[std::to_string(i + 1)] = {r3(r.leds.leds[i].r), r3(r.leds.leds[i].g), r3(r.leds.leds[i].b)};
    j["leds"] = leds;
  }
  if (!r.logs.empty()) {
    json logs = json::array();
    for (const TextLine& l : r.logs) logs.push_back(std::string(l.view()));
    j["log"] = logs;
  }
  return j;
}

json errorJson(int tick, const ScriptError& e) {
  json j = {{"tick", tick}, {"error", e.message}, {"file", e.file}, {"line", e.line}, {"traceback", e.traceback}};
  if (e.budget) j["budget"] = true;
  if (e.memory) j["memory"] = true;
  return j;
}

int runBehave(const BehaveOptions& o, std::ostream& out) {
  ScriptedWorld world;
  try {
    if (!o.world.empty()) world.loadFile(o.world);
  } catch (const std::exception& e) {
    out << json{{"tick", 0}, {"error", e.what()}, {"file", o.world}}.dump() << std::endl;
    return 2;
  }
  Rng rng = Rng::stream(o.seed, 0x4C7561);
  LuaEngine engine(o.limits, &rng);
  engine.setRecordCalls(true);
  LoadSpec spec;
  const std::filesystem::path script(o.script);
  spec.searchDirs.push_back(script.has_parent_path() ? script.parent_path().string() : ".");
  if (o.libDirs.empty()) spec.searchDirs.push_back(defaultBehaviorsDir());
  for (const auto& d : o.libDirs) spec.searchDirs.push_back(d);
  spec.entry = o.script;
  spec.root = o.root;
  bool failed = false;
  std::vector<bool> satisfied;
  auto emit = [&](int tick, const json& line) {
    out << line.dump() << std::endl;
    if (o.check) {
      if (auto m = checkTick(world.expectations(), tick, line, satisfied)) {
        out << json{{"check_failed", *m}}.dump() << std::endl;
        failed = true;
      } else if (line.contains("error") && !(world.expectations() && [&] {
                   for (const auto& e : world.expectations())
                     if (e["error"] && ((e["tick"] && e["tick"].as<int>() == tick) ||
                                        (e["ticks"] && e["ticks"][0].as<int>() <= tick && tick <= e["ticks"][1].as<int>())))
                       return true;
                   return false;
                 }())) {
        failed = true;
      }
    } else if (line.contains("error")) {
      failed = true;
    }
  };
  auto finish = [&] {
    if (o.check) {
      if (auto m = unsatisfied(world.expectations(), satisfied)) {
        out << json{{"check_failed", *m}}.dump() << std::endl;
        failed = true;
      }
    }
    return failed ? 1 : 0;
  };
  if (!engine.load(spec)) {
    emit(0, errorJson(0, engine.error()));
    return o.check ? finish() : 1;
  }
  Requests requests;
  for (int n = 1; n <= o.ticks; ++n) {
    world.beginTick(n);
    WorldInput input = world.input();
    input.role = requests.team.role;
    if (!engine.tick(input, requests)) {
      emit(n, errorJson(n, engine.error()));
      world.endTick(Requests{});
      continue;
    }
    json output = json::array();
    for (const TextLine& l : requests.output) output.push_back(std::string(l.view()));
    emit(n, json{{"tick", n},
                 {"behavior", engine.running()},
                 {"state", engine.state()},
                 {"calls", engine.calls()},
                 {"output", output},
                 {"requests", requestsJson(requests)}});
    world.endTick(requests);
  }
  return finish();
}

}  // namespace trot::behaviors
