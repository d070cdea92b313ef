#include "trot/framework/field_model.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "trot/framework/yaml_reader.hpp"

#ifndef TROT_SOURCE_DATA_DIR
#define TROT_SOURCE_DATA_DIR ""
#endif
#ifndef TROT_INSTALL_DATA_DIR
#define TROT_INSTALL_DATA_DIR "/usr/share/trot/data"
#endif

namespace trot {
namespace {

// The field file's reader: the shared checks, numbers as float, and symbolic colours.
class Reader : public detail::YamlReader<FieldError> {
 public:
  using YamlReader::YamlReader;

  float number(const YAML::Node& parent, const std::string& name, const std::string& path, double min, double max) const {
    return static_cast<float>(YamlReader::number(parent, name, path, min, max));
  }

  SymbolicColor colour(const YAML::Node& parent, const std::string& name, const std::string& path,
                       std::initializer_list<SymbolicColor> allowed) const {
    const std::string value = text(parent, name, path);
    std::string names;
    for (SymbolicColor c : allowed) {
      if (symbolicColorName(c) == value) return c;
      names += (names.empty() ? "" : ", ") + std::string(symbolicColorName(c));
    }
    fail(parent[name], path, "colour '" + value + "' not allowed; allowed: " + names);
  }
};

}  // namespace

Vec2 GoalModel::leftPost() const {
  // Looking from the centre towards the goal: at +x, left is +y; at -x, left is -y.
  const float side = x > 0.0F ? 1.0F : -1.0F;
  return {x, side * width / 2.0F};
}
Vec2 GoalModel::rightPost() const {
  const float side = x > 0.0F ? 1.0F : -1.0F;
  return {x, -side * width / 2.0F};
}

std::vector<LineSegment> FieldModel::lines() const {
  const float hx = halfLength();
  const float hy = halfWidth();
  std::vector<LineSegment> out = {
      {{-hx, hy}, {hx, hy}}, {{-hx, -hy}, {hx, -hy}}, {{-hx, -hy}, {-hx, hy}},
      {{hx, -hy}, {hx, hy}}, {{0.0F, -hy}, {0.0F, hy}},
  };
  for (float end : {-hx, hx}) {
    const float inner = end > 0 ? end - goalBoxDepth : end + goalBoxDepth;
    out.push_back({{end, goalBoxWidth / 2.0F}, {inner, goalBoxWidth / 2.0F}});
    out.push_back({{end, -goalBoxWidth / 2.0F}, {inner, -goalBoxWidth / 2.0F}});
    out.push_back({{inner, -goalBoxWidth / 2.0F}, {inner, goalBoxWidth / 2.0F}});
  }
  return out;
}

bool FieldModel::insideField(Vec2 p, float margin) const {
  return std::abs(p.x) <= halfLength() + margin && std::abs(p.y) <= halfWidth() + margin;
}

bool FieldModel::onCarpet(Vec2 p) const {
  return std::abs(p.x) <= halfLength() + fringeEnd && std::abs(p.y) <= halfWidth() + fringeSide;
}

int FieldModel::beaconIndex(SymbolicColor top, SymbolicColor bottom) const {
  for (std::size_t i = 0; i < beacons.size(); ++i)
    if (beacons[i].top == top && beacons[i].bottom == bottom) return static_cast<int>(i);
  return -1;
}

const GoalModel& FieldModel::goal(SymbolicColor colour) const { return goals[0].colour == colour ? goals[0] : goals[1]; }

FieldModel parseField(const std::string& yamlText, const std::string& sourceName) {
  const YAML::Node root = detail::parseYaml<FieldError>(yamlText, sourceName);
  const Reader r(sourceName);
  if (!root.IsMap()) throw FieldError(sourceName + ":1: a field file is a map with format, version, field, goals, beacons");
  r.allowKeys(root, "", {"format", "version", "name", "field", "goal_box", "goals", "beacon_geometry", "beacons", "ball"});
  if (r.text(root, "format", "format") != "trot-field") r.fail(root["format"], "format", "must be 'trot-field'");
  if (r.number(root, "version", "version", 1, 1) != 1.0F) r.fail(root["version"], "version", "unsupported");
  FieldModel f;
  f.sourcePath = sourceName;
  f.name = root["name"].IsDefined() ? root["name"].as<std::string>() : sourceName;
  const YAML::Node field = r.child(root, "field", "field");
  r.allowKeys(field, "field", {"length", "width", "line_width", "center_circle_diameter", "fringe_side", "fringe_end"});
  f.length = r.number(field, "length", "field.length", 1000, 20000);
  f.width = r.number(field, "width", "field.width", 1000, 20000);
  f.lineWidth = r.number(field, "line_width", "field.line_width", 1, 200);
  f.centerCircleDiameter = r.number(field, "center_circle_diameter", "field.center_circle_diameter", 0, 5000);
  f.fringeSide = r.number(field, "fringe_side", "field.fringe_side", 0, 2000);
  f.fringeEnd = r.number(field, "fringe_end", "field.fringe_end", 0, 2000);
  const YAML::Node box = r.child(root, "goal_box", "goal_box");
  r.allowKeys(box, "goal_box", {"width", "depth"});
  f.goalBoxWidth = r.number(box, "width", "goal_box.width", 0, f.width);
  f.goalBoxDepth = r.number(box, "depth", "goal_box.depth", 0, f.length / 2);
  const YAML::Node goals = r.child(root, "goals", "goals");
  if (!goals.IsSequence() || goals.size() != 2) r.fail(goals, "goals", "expected a list of exactly 2 goals");
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string p = "goals[" + std::to_string(i) + "]";
    const YAML::Node g = goals[i];
    r.allowKeys(g, p, {"colour", "x", "width", "height", "depth"});
    GoalModel goal;
    goal.colour = r.colour(g, "colour", p + ".colour", {SymbolicColor::Yellow, SymbolicColor::LightBlue});
    goal.x = r.number(g, "x", p + ".x", -f.length, f.length);
    if (std::abs(std::abs(goal.x) - f.halfLength()) > 1.0F)
      r.fail(g["x"], p + ".x", "must be on a goal line; allowed: -" + std::to_string(static_cast<int>(f.halfLength())) +
                                   " or " + std::to_string(static_cast<int>(f.halfLength())));
    goal.width = r.number(g, "width", p + ".width", 100, f.width);
    goal.height = r.number(g, "height", p + ".height", 50, 2000);
    goal.depth = r.number(g, "depth", p + ".depth", 50, 2000);
    f.goals[i] = goal;
  }
  if (f.goals[0].x > f.goals[1].x) std::swap(f.goals[0], f.goals[1]);
  if (f.goals[0].x > 0 || f.goals[1].x < 0) r.fail(goals, "goals", "one goal must be at each end");
  if (f.goals[0].colour == f.goals[1].colour) r.fail(goals, "goals", "the two goals must differ in colour");
  const YAML::Node bg = r.child(root, "beacon_geometry", "beacon_geometry");
  r.allowKeys(bg, "beacon_geometry", {"radius", "white_height", "band_height"});
  f.beaconRadius = r.number(bg, "radius", "beacon_geometry.radius", 5, 500);
  f.beaconWhiteHeight = r.number(bg, "white_height", "beacon_geometry.white_height", 0, 2000);
  f.beaconBandHeight = r.number(bg, "band_height", "beacon_geometry.band_height", 10, 1000);
  const YAML::Node beacons = r.child(root, "beacons", "beacons");
  if (!beacons.IsSequence() || beacons.size() > 8) r.fail(beacons, "beacons", "expected a list of at most 8 beacons");
  for (std::size_t i = 0; i < beacons.size(); ++i) {
    const std::string p = "beacons[" + std::to_string(i) + "]";
    const YAML::Node b = beacons[i];
    r.allowKeys(b, p, {"name", "x", "y", "top", "bottom"});
    BeaconModel beacon;
    beacon.name = r.text(b, "name", p + ".name");
    beacon.position = {r.number(b, "x", p + ".x", -20000, 20000), r.number(b, "y", p + ".y", -20000, 20000)};
    const auto colours = {SymbolicColor::Pink, SymbolicColor::Yellow, SymbolicColor::LightBlue};
    beacon.top = r.colour(b, "top", p + ".top", colours);
    beacon.bottom = r.colour(b, "bottom", p + ".bottom", colours);
    if ((beacon.top == SymbolicColor::Pink) == (beacon.bottom == SymbolicColor::Pink))
      r.fail(b, p, "a beacon has exactly one pink band and one goal-colour band");
    if (f.beaconIndex(beacon.top, beacon.bottom) >= 0) r.fail(b, p, "two beacons with the same colours cannot be told apart");
    f.beacons.push_back(beacon);
  }
  const YAML::Node ball = r.child(root, "ball", "ball");
  r.allowKeys(ball, "ball", {"diameter", "mass_g"});
  f.ballDiameter = r.number(ball, "diameter", "ball.diameter", 10, 500);
  f.ballMassG = r.number(ball, "mass_g", "ball.mass_g", 1, 5000);
  return f;
}

FieldModel loadField(const std::string& path) {
  return parseField(detail::readTextFile<FieldError>(path, "field file"), path);
}

std::string dataPath(const std::string& relative) {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("TROT_DATA_DIR"); env != nullptr && *env != '\0') {
    const fs::path p = fs::path(env) / relative;
    if (fs::exists(p)) return p.string();
  }
  for (const char* base : {TROT_INSTALL_DATA_DIR, TROT_SOURCE_DATA_DIR}) {
    if (*base == '\0') continue;
    const fs::path p = fs::path(base) / relative;
    if (fs::exists(p)) return p.string();
  }
  return (fs::path(TROT_SOURCE_DATA_DIR) / relative).string();
}

std::string defaultFieldPath() { return dataPath("fields/fll2006.yaml"); }

}  // namespace trot
