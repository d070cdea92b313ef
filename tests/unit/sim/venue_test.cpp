// Venue files: the shipped second venue loads, every refusal names file:line and the key, and a
// venue changes only what it says (the default venue renders as RenderOptions{} does).
#include "trot/sim/venue.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace trot;
using namespace trot::sim;

namespace {
const std::string kHeader = "format: trot-venue\nversion: 1\nname: t\n";

// The error parseVenue gives, or "" when it accepts.
std::string refusal(const std::string& text) {
  try {
    parseVenue(text, "v.yaml");
  } catch (const VenueError& e) {
    return e.what();
  }
  return "";
}

// Frames of one scene: a robot in front of the camera, the ball beside it.
struct Frame {
  std::vector<std::uint8_t> yuyv = std::vector<std::uint8_t>(208 * 160 * 2);
  std::vector<std::uint8_t> labels = std::vector<std::uint8_t>(208 * 160);
  VisibleObjects visible;
};
Frame renderScene(const RenderOptions& options) {
  const FieldModel field = loadField(defaultFieldPath());
  Renderer renderer(field, options, 3);
  Scene scene;
  scene.ballX = 500.0;
  scene.ballY = 250.0;
  scene.robots[0] = SceneRobot{700.0, -100.0, 1.2, Uniform::Red, true};
  Frame f;
  renderer.render(scene, cameraLookingAt(0.0, 0.0, 200.0, 0.0, 0.25), f.yuyv.data(), f.labels.data(), f.visible);
  return f;
}
}  // namespace

TEST(Venue, ShippedSecondVenueLoads) {
  const Venue v = loadVenue(std::string(TROT_SOURCE_DIR) + "/data/venues/hall_b.yaml");
  EXPECT_EQ(v.name, "hall_b");
  EXPECT_DOUBLE_EQ(v.render.lightLevel, 0.85);
  EXPECT_DOUBLE_EQ(v.render.lightColour[2], 0.8);
  EXPECT_DOUBLE_EQ(v.matchLightMin, 0.75);
  EXPECT_DOUBLE_EQ(v.render.noiseY, 6.0);
  EXPECT_EQ(v.render.robotBody, kRobotBodyMaterial);
  EXPECT_DOUBLE_EQ(v.render.palette[static_cast<std::size_t>(SymbolicColor::Orange)].g, 95.0);
}

TEST(Venue, OnlyTheHeaderIsTheDefaultVenue) {
  const Venue v = parseVenue(kHeader, "v.yaml");
  const RenderOptions d;
  EXPECT_EQ(v.render.robotBody, d.robotBody);
  EXPECT_DOUBLE_EQ(v.render.lightLevel, 1.0);
  for (std::size_t m = 0; m < kMaterialCount; ++m) EXPECT_DOUBLE_EQ(v.render.palette[m].r, d.palette[m].r);
  const Frame a = renderScene(v.render), b = renderScene(RenderOptions{});
  EXPECT_EQ(a.yuyv, b.yuyv);
  EXPECT_EQ(a.labels, b.labels);
}

TEST(Venue, RefusalsNameTheLineAndTheKey) {
  EXPECT_EQ(refusal("format: trot-field\nversion: 1\nname: t\n"), "v.yaml:1: key 'format': must be 'trot-venue'");
  EXPECT_EQ(refusal(kHeader + "lights: {}\n"),
            "v.yaml:4: key 'lights': unknown key; allowed: format, version, name, light, camera, materials");
  EXPECT_EQ(refusal(kHeader + "light:\n  level: 3\n"),
            "v.yaml:5: key 'light.level': value 3 out of range; allowed: [0.2, 2]");
  EXPECT_EQ(refusal(kHeader + "light:\n  colour: [1, 1]\n"),
            "v.yaml:5: key 'light.colour': expected a list of 3 numbers in [0.2, 1.5]");
  EXPECT_EQ(refusal(kHeader + "light:\n  match_range: [1.0, 0.5]\n"),
            "v.yaml:5: key 'light.match_range': the first factor exceeds the second");
  EXPECT_EQ(refusal(kHeader + "materials:\n  orange: [255, 300, 0]\n"),
            "v.yaml:5: key 'materials.orange[1]': value 300 out of range; allowed: [0, 255]");
  EXPECT_EQ(refusal(kHeader + "materials:\n  orange: [255, x, 0]\n"),
            "v.yaml:5: key 'materials.orange[1]': not a number; allowed: number in [0, 255]");
  EXPECT_NE(refusal(kHeader + "materials:\n  purple: [1, 2, 3]\n")
                .find("v.yaml:5: key 'materials.purple': unknown material; allowed: hall, white"),
            std::string::npos);
  EXPECT_EQ(refusal(kHeader + "camera:\n  blur: maybe\n"), "v.yaml:5: key 'camera.blur': expected true or false");
  EXPECT_EQ(refusal(kHeader + "name: [\n"), "v.yaml:5: YAML syntax error: end of sequence flow not found");
  EXPECT_EQ(refusal("version: 1\nname: t\n"), "v.yaml:1: key 'format': missing");
  EXPECT_EQ(refusal(kHeader + "materials:\n  [a]: [1, 2, 3]\n").rfind("v.yaml:5: ", 0), 0U);  // a list as a key
  EXPECT_EQ(refusal("- 1\n"), "v.yaml:1: a venue file is a map with format, version, name, light, camera, materials");
}

TEST(Venue, MissingFileIsNamed) {
  try {
    loadVenue("/nonexistent/venue.yaml");
    FAIL();
  } catch (const VenueError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/venue.yaml: cannot open venue file");
  }
}

TEST(Venue, GreyBodiesAreUnlabelledAndRenderInTheirColour) {
  RenderOptions options;
  options.robotBody = kRobotBodyMaterial;
  options.palette[kRobotBodyMaterial] = Rgb{100, 100, 100};
  const Frame grey = renderScene(options), white = renderScene(RenderOptions{});
  int body = 0;
  for (std::size_t p = 0; p < grey.labels.size(); ++p) {
    ASSERT_LE(grey.labels[p], kSymbolicColorCount);
    if (white.labels[p] != static_cast<std::uint8_t>(SymbolicColor::White) || grey.labels[p] != 0) continue;
    // Where the default venue showed a white body the grey one shows an unlabelled, darker one.
    if (white.yuyv[p * 2] < 150) continue;  // a beacon base or line in shade, not the body
    ++body;
    EXPECT_LT(grey.yuyv[p * 2], 130) << p;
  }
  EXPECT_GT(body, 50);
}

TEST(Venue, LightLevelAndColourScaleTheImage) {
  RenderOptions dim;
  dim.lightLevel = 0.5;
  dim.noiseY = dim.noiseUV = 0.0;
  RenderOptions bright;
  bright.noiseY = bright.noiseUV = 0.0;
  RenderOptions blue = bright;
  blue.lightColour = {0.6, 0.8, 1.2};
  const Frame d = renderScene(dim), b = renderScene(bright), c = renderScene(blue);
  double sumD = 0, sumB = 0, sumU = 0, sumUBlue = 0;
  for (std::size_t i = 0; i < b.yuyv.size(); i += 4) {
    sumD += d.yuyv[i];
    sumB += b.yuyv[i];
    sumU += b.yuyv[i + 1];
    sumUBlue += c.yuyv[i + 1];
  }
  EXPECT_NEAR(sumD / sumB, 0.5, 0.02);
  EXPECT_GT(sumUBlue, sumU * 1.05);  // bluer light: more U
  EXPECT_EQ(d.labels, b.labels);
}
