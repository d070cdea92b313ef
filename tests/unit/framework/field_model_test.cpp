#include <gtest/gtest.h>

#include "trot/framework/field_model.hpp"

namespace {
std::string validField() {
  return R"(format: trot-field
version: 1
field: {length: 5400, width: 3600, line_width: 25, center_circle_diameter: 360, fringe_side: 200, fringe_end: 300}
goal_box: {width: 1300, depth: 650}
goals:
  - {colour: light_blue, x: -2700, width: 800, height: 300, depth: 300}
  - {colour: yellow, x: 2700, width: 800, height: 300, depth: 300}
beacon_geometry: {radius: 50, white_height: 200, band_height: 100}
beacons:
  - {name: a, x: 1350, y: 1950, top: pink, bottom: yellow}
  - {name: b, x: 1350, y: -1950, top: yellow, bottom: pink}
ball: {diameter: 80, mass_g: 50}
)";
}

std::string errorOf(const std::string& text) {
  try {
    trot::parseField(text, "test.yaml");
  } catch (const trot::FieldError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(FieldModel, DefaultFieldMatchesTheDesignCard) {
  const trot::FieldModel f = trot::loadField(trot::defaultFieldPath());
  EXPECT_FLOAT_EQ(f.length, 5400.0F);
  EXPECT_FLOAT_EQ(f.width, 3600.0F);
  ASSERT_EQ(f.beacons.size(), 4U);
  for (const auto& b : f.beacons) {
    EXPECT_FLOAT_EQ(std::abs(b.position.x), 1350.0F);
    EXPECT_FLOAT_EQ(std::abs(b.position.y), 1800.0F + 150.0F);
  }
  EXPECT_EQ(f.goals[0].colour, trot::SymbolicColor::LightBlue);
  EXPECT_FLOAT_EQ(f.goals[1].x, 2700.0F);
  EXPECT_EQ(f.beaconIndex(trot::SymbolicColor::Pink, trot::SymbolicColor::Yellow), 0);
  EXPECT_EQ(f.lines().size(), 11U);
}

TEST(FieldModel, ParsesValidText) { EXPECT_EQ(errorOf(validField()), ""); }

TEST(FieldModel, OutOfRangeNamesFileLineKeyAndRange) {
  std::string text = validField();
  text.replace(text.find("length: 5400"), 12, "length: 99");
  const std::string e = errorOf(text);
  EXPECT_NE(e.find("test.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("field.length"), std::string::npos) << e;
  EXPECT_NE(e.find("[1000, 20000]"), std::string::npos) << e;
}

TEST(FieldModel, UnknownKeyAndBadColourAreRefused) {
  std::string typo = validField();
  typo.replace(typo.find("line_width"), 10, "line_widht");
  EXPECT_NE(errorOf(typo).find("unknown key"), std::string::npos);
  std::string colour = validField();
  colour.replace(colour.find("bottom: yellow"), 14, "bottom: green");
  const std::string e = errorOf(colour);
  EXPECT_NE(e.find("beacons[0].bottom"), std::string::npos) << e;
  EXPECT_NE(e.find("allowed: pink, yellow, light_blue"), std::string::npos) << e;
}

TEST(FieldModel, MissingKeyAndDuplicateBeaconsAreRefused) {
  std::string missing = validField();
  missing.replace(missing.find("ball: {diameter: 80, mass_g: 50}"), 32, "");
  EXPECT_NE(errorOf(missing).find("'ball': missing"), std::string::npos) << errorOf(missing);
  std::string dup = validField();
  dup.replace(dup.find("top: yellow, bottom: pink"), 25, "top: pink, bottom: yellow");
  EXPECT_NE(errorOf(dup).find("cannot be told apart"), std::string::npos);
}
