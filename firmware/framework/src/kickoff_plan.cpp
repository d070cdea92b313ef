#include "trot/framework/kickoff_plan.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace trot {
namespace {

std::string fmt(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

class PlanReader {
 public:
  explicit PlanReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& why) const {
    const int line = node.IsDefined() ? node.Mark().line + 1 : 0;
    throw KickoffError(source_ + ":" + std::to_string(line > 0 ? line : 1) + ": key '" + key + "': " + why);
  }

  YAML::Node child(const YAML::Node& parent, const std::string& name, const std::string& path) const {
    const YAML::Node node = parent[name];
    if (!node.IsDefined()) fail(parent, path, "missing");
    return node;
  }

  double number(const YAML::Node& parent, const std::string& name, const std::string& path, double min,
                double max) const {
    const YAML::Node node = child(parent, name, path);
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, path, "not a number; allowed: number in [" + fmt(min) + ", " + fmt(max) + "]");
    }
    if (!std::isfinite(value) || value < min || value > max)
      fail(node, path, "value " + fmt(value) + " out of range; allowed: [" + fmt(min) + ", " + fmt(max) + "]");
    return value;
  }

  void allowKeys(const YAML::Node& map, const std::string& path, std::initializer_list<const char*> keys) const {
    if (!map.IsMap()) fail(map, path.empty() ? "(top)" : path, "expected a map");
    for (const auto& item : map) {
      const std::string key = item.first.as<std::string>();
      bool known = false;
      for (const char* k : keys) known = known || key == k;
      if (!known) {
        std::string list;
        for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
        fail(item.first, path.empty() ? key : path + "." + key, "unknown key; allowed: " + list);
      }
    }
  }

 private:
  std::string source_;
};

// Reads a list of slots; `seen` marks the players given. `receiving`: must stay outside the
// centre circle.
void readSlots(const PlanReader& r, const YAML::Node& list, const std::string& name, const FieldModel& field,
               bool receiving, std::array<Pose2, KickoffPlan::kPlayers>& out,
               std::array<bool, KickoffPlan::kPlayers>& seen) {
  if (!list.IsSequence() || list.size() == 0 || list.size() > KickoffPlan::kPlayers)
    r.fail(list, name, "expected a list of 1 to " + std::to_string(KickoffPlan::kPlayers) + " slots");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string p = name + "[" + std::to_string(i) + "]";
    const YAML::Node s = list[i];
    r.allowKeys(s, p, {"player", "x", "y", "theta"});
    const double player = r.number(s, "player", p + ".player", 1, KickoffPlan::kPlayers);
    if (player != std::floor(player)) r.fail(s["player"], p + ".player", "not a whole number; allowed: 1 to 4");
    const auto index = static_cast<std::size_t>(player) - 1;
    if (seen[index]) r.fail(s["player"], p + ".player", "player " + fmt(player) + " given twice");
    seen[index] = true;
    Pose2 pose;
    pose.x = static_cast<float>(r.number(s, "x", p + ".x", -field.halfLength(), 0.0));
    pose.y = static_cast<float>(r.number(s, "y", p + ".y", -field.halfWidth(), field.halfWidth()));
    pose.theta = static_cast<float>(r.number(s, "theta", p + ".theta", -std::numbers::pi, std::numbers::pi));
    if (receiving && std::hypot(pose.x, pose.y) < field.centerCircleDiameter / 2.0F)
      r.fail(s, p, "inside the centre circle (radius " + fmt(field.centerCircleDiameter / 2.0F) +
                       " mm); only a kicking slot may be there");
    out[index] = pose;
  }
}

}  // namespace

Pose2 KickoffPlan::slot(int player, bool kickingTeam) const {
  const auto i = static_cast<std::size_t>(std::clamp(player, 1, kPlayers) - 1);
  return kickingTeam && kickingSet[i] ? kicking[i] : slots[i];
}

KickoffPlan parseKickoffPlan(const std::string& yamlText, const std::string& sourceName, const FieldModel& field) {
  YAML::Node root;
  try {
    root = YAML::Load(yamlText);
  } catch (const YAML::Exception& e) {
    throw KickoffError(sourceName + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  const PlanReader r(sourceName);
  if (!root.IsMap()) throw KickoffError(sourceName + ":1: a kick-off file is a map with format, version, slots");
  r.allowKeys(root, "", {"format", "version", "name", "slots", "kicking"});
  const YAML::Node format = r.child(root, "format", "format");
  if (!format.IsScalar() || format.Scalar() != "trot-kickoff") r.fail(format, "format", "must be 'trot-kickoff'");
  r.number(root, "version", "version", 1, 1);
  KickoffPlan plan;
  plan.sourcePath = sourceName;
  plan.name = root["name"].IsDefined() && root["name"].IsScalar() ? root["name"].Scalar() : sourceName;
  std::array<bool, KickoffPlan::kPlayers> seen{};
  const YAML::Node slots = r.child(root, "slots", "slots");
  readSlots(r, slots, "slots", field, true, plan.slots, seen);
  for (std::size_t i = 0; i < seen.size(); ++i)
    if (!seen[i]) r.fail(slots, "slots", "no slot for player " + std::to_string(i + 1) + "; every player 1 to 4 needs one");
  if (root["kicking"].IsDefined()) readSlots(r, root["kicking"], "kicking", field, false, plan.kicking, plan.kickingSet);
  return plan;
}

KickoffPlan loadKickoffPlan(const std::string& path, const FieldModel& field) {
  std::ifstream in(path);
  if (!in) throw KickoffError(path + ": cannot open kick-off file");
  std::stringstream text;
  text << in.rdbuf();
  return parseKickoffPlan(text.str(), path, field);
}

std::string defaultKickoffPath() { return dataPath("kickoff/fll2006.yaml"); }

}  // namespace trot
