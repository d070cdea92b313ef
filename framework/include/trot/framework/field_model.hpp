#pragma once
// The field as data (data/fields/*.yaml): dimensions, goals, beacons, lines. Shared by the
// simulator, localisation, vision and behaviours, so there is one source of truth.
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "trot/representations/geometry.hpp"
#include "trot/representations/symbolic_color.hpp"

namespace trot {

class FieldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GoalModel {
  SymbolicColor colour = SymbolicColor::Yellow;
  float x = 0.0F;  // goal line
  float width = 0.0F;
  float height = 0.0F;
  float depth = 0.0F;
  Vec2 leftPost() const;   // seen from the field centre looking at the goal
  Vec2 rightPost() const;
  Vec2 center() const { return {x, 0.0F}; }
};

struct BeaconModel {
  std::string name;
  Vec2 position;
  SymbolicColor top = SymbolicColor::Pink;
  SymbolicColor bottom = SymbolicColor::Yellow;
};

struct LineSegment {
  Vec2 from;
  Vec2 to;
};

struct FieldModel {
  std::string name;
  std::string sourcePath;
  float length = 5400.0F;
  float width = 3600.0F;
  float lineWidth = 25.0F;
  float centerCircleDiameter = 360.0F;
  float fringeSide = 200.0F;
  float fringeEnd = 300.0F;
  float goalBoxWidth = 1300.0F;
  float goalBoxDepth = 650.0F;
  std::array<GoalModel, 2> goals{};  // [0] at -x, [1] at +x
  float beaconRadius = 50.0F;
  float beaconWhiteHeight = 200.0F;
  float beaconBandHeight = 100.0F;
  std::vector<BeaconModel> beacons;
  float ballDiameter = 80.0F;
  float ballMassG = 50.0F;

  // Straight white lines (centre lines of the paint): boundary, halfway, goal boxes.
  std::vector<LineSegment> lines() const;
  bool insideField(Vec2 p, float margin = 0.0F) const;
  bool onCarpet(Vec2 p) const;
  float halfLength() const { return length / 2.0F; }
  float halfWidth() const { return width / 2.0F; }
  // Index of the beacon with these band colours (top, bottom), or -1.
  int beaconIndex(SymbolicColor top, SymbolicColor bottom) const;
  const GoalModel& goal(SymbolicColor colour) const;
};

// Throws FieldError naming file:line, key and allowed range.
FieldModel loadField(const std::string& path);
FieldModel parseField(const std::string& yamlText, const std::string& sourceName);
// The default field (data/fields/fll2006.yaml), looked up from TROT_DATA_DIR or the source tree.
std::string defaultFieldPath();
// Finds a data file: $TROT_DATA_DIR/<relative>, then the installed share dir, then the source tree.
std::string dataPath(const std::string& relative);

}  // namespace trot
