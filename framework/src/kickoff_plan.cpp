#include "trot/framework/kickoff_plan.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "trot/framework/yaml_reader.hpp"

namespace trot {
namespace {

using PlanReader = detail::YamlReader<KickoffError>;
using detail::formatNumber;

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
    if (seen[index]) r.fail(s["player"], p + ".player", "player " + formatNumber(player) + " given twice");
    seen[index] = true;
    Pose2 pose;
    pose.x = static_cast<float>(r.number(s, "x", p + ".x", -field.halfLength(), 0.0));
    pose.y = static_cast<float>(r.number(s, "y", p + ".y", -field.halfWidth(), field.halfWidth()));
    pose.theta = static_cast<float>(r.number(s, "theta", p + ".theta", -std::numbers::pi, std::numbers::pi));
    if (receiving && std::hypot(pose.x, pose.y) < field.centerCircleDiameter / 2.0F)
      r.fail(s, p, "inside the centre circle (radius " + formatNumber(field.centerCircleDiameter / 2.0F) +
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
  const YAML::Node root = detail::parseYaml<KickoffError>(yamlText, sourceName);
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
  return parseKickoffPlan(detail::readTextFile<KickoffError>(path, "kick-off file"), path, field);
}

std::string defaultKickoffPath() { return dataPath("kickoff/fll2006.yaml"); }

}  // namespace trot
