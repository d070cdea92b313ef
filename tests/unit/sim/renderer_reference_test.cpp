// The renderer against its references: every pixel of the carpet and the ball against the per-pixel
// reference of the ray and shading maths (tests/support/reference_renderer.hpp), and whole match
// views against golden images (tests/data/renderer/golden.txt), whose tolerance is checked too.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "reference_renderer.hpp"
#include "trot/sim/referee.hpp"
#include "trot/sim/renderer.hpp"
#include "trot/sim/world.hpp"

using namespace trot;
using namespace trot::sim;
using reference::Image;

namespace {
Scene matchScene(const FieldModel& field, int viewer) {
  World world(field, WorldOptions{}, 1);
  for (Uniform t : {Uniform::Red, Uniform::Blue})
    for (int p = 1; p <= 4; ++p) {
      double x = 0, y = 0, th = 0;
      Referee::kickoffPose(field, Referee::firstHalfOwnGoalSign(t), p, t == Uniform::Red, x, y, th);
      world.addRobot(t, p, x, y, th);
    }
  world.placeBall(600.0, 100.0);
  return world.scene(viewer);
}

RenderOptions noiseless(bool blur) {
  RenderOptions options;
  options.noiseY = 0.0;
  options.noiseUV = 0.0;
  options.blur = blur;
  return options;
}

// ---- Golden images ------------------------------------------------------------------------

// A golden view: a match scene from a camera pose, rendered without sensor noise (the noise is
// the same table lookup for every pixel; the properties test below and the match baselines hold
// it). `close` adds two robots beside and just behind the camera (their boxes cross the near
// plane). Cameras stand where a robot's head can be: not inside another robot's body (blue's
// player 4 waits at (-405, 0) for the kick-off).
struct GoldenView {
  const char* name;
  double x, y, z, yaw, pitch;
  bool close;
};
constexpr GoldenView kGoldenViews[] = {
    {"kickoff-forward", -300, -250, 250, 0.0, 0.2, false},  {"centre-down", 0, 0, 250, 0.0, 0.6, true},
    {"yellow-goal", 1500, 0, 250, 0.0, 0.1, false},         {"blue-corner", -2000, 1200, 200, -0.6, 0.3, false},
    {"beacons-across", 2200, -1500, 260, 2.5, 0.15, false}, {"sky-sideways", 0, 0, 250, 1.57, -0.2, true},
    {"low-near-robots", -600, 50, 120, 0.05, 0.5, true},    {"blue-goal-far", 2600, 0, 250, 3.14, 0.05, false}};

constexpr const char* kGoldenFormat = "trot-renderer-golden 1";
std::string goldenPath() { return std::string(TROT_SOURCE_DIR) + "/tests/data/renderer/golden.txt"; }

Image renderGolden(const FieldModel& field, const GoldenView& view) {
  Scene scene = matchScene(field, 3);
  if (view.close) {
    scene.robots[8] = SceneRobot{-250.0, 160.0, 0.4, Uniform::Blue, true};
    scene.robots[9] = SceneRobot{-420.0, -120.0, -0.3, Uniform::Red, true};
  }
  const CameraView camera = cameraLookingAt(view.x, view.y, view.z, view.yaw, view.pitch);
  Renderer renderer(field, noiseless(true), 5);
  Image image(camera);
  reference::render(renderer, scene, camera, image);
  return image;
}

// One plane of one row as runs: "value" or "value*count", space-separated.
void writeRuns(std::ostream& out, const std::uint8_t* values, int count, int stride) {
  for (int i = 0; i < count;) {
    int end = i + 1;
    while (end < count && values[end * stride] == values[i * stride]) ++end;
    out << (i > 0 ? " " : "") << static_cast<int>(values[i * stride]);
    if (end - i > 1) out << '*' << end - i;
    i = end;
  }
  out << '\n';
}

bool readRuns(std::istream& in, std::uint8_t* values, int count, int stride) {
  std::string line;
  if (!std::getline(in, line)) return false;
  std::istringstream runs(line);
  std::string token;
  int i = 0;
  while (runs >> token) {
    const auto star = token.find('*');
    const int value = std::stoi(token.substr(0, star));
    const int length = star == std::string::npos ? 1 : std::stoi(token.substr(star + 1));
    for (int k = 0; k < length && i < count; ++k, ++i) values[i * stride] = static_cast<std::uint8_t>(value);
  }
  return i == count;
}

void writeGolden(std::ostream& out, const std::string& name, const Image& image) {
  out << "image " << name << ' ' << image.width << ' ' << image.height << '\n';
  out << "objects " << image.visible.count << '\n';
  out.precision(17);
  for (int i = 0; i < image.visible.count; ++i) {
    const VisibleObject& o = image.visible.objects[static_cast<std::size_t>(i)];
    out << static_cast<int>(o.kind) << ' ' << o.index << ' ' << o.pixels << ' ' << o.u << ' ' << o.v << '\n';
  }
  const auto w = static_cast<std::size_t>(image.width);
  for (int v = 0; v < image.height; ++v) {
    const std::uint8_t* row = image.yuyv.data() + static_cast<std::size_t>(v) * w * 2;
    const std::uint8_t* labels = image.labels.data() + static_cast<std::size_t>(v) * w;
    if (v > 0 && std::equal(row, row + 2 * w, row - 2 * w) && std::equal(labels, labels + w, labels - w)) {
      out << "row " << v << " same\n";
      continue;
    }
    out << "row " << v << '\n';
    writeRuns(out, labels, image.width, 1);
    writeRuns(out, row, image.width, 2);
    writeRuns(out, row + 1, image.width / 2, 4);
    writeRuns(out, row + 3, image.width / 2, 4);
  }
}

// Reads the next image of the file into `image` (sized by the file), false at the end.
bool readGolden(std::istream& in, std::string& name, std::optional<Image>& image) {
  std::string word;
  int width = 0, height = 0, count = 0;
  if (!(in >> word >> name >> width >> height) || word != "image") return false;
  CameraView size;
  size.width = width;
  size.height = height;
  image.emplace(size);
  if (!(in >> word >> count) || word != "objects") return false;
  image->visible.count = count;
  for (int i = 0; i < count; ++i) {
    VisibleObject& o = image->visible.objects[static_cast<std::size_t>(i)];
    int kind = 0;
    in >> kind >> o.index >> o.pixels >> o.u >> o.v;
    o.kind = static_cast<ObjectKind>(kind);
  }
  const auto w = static_cast<std::size_t>(width);
  for (int v = 0; v < height; ++v) {
    int row = -1;
    if (!(in >> word >> row) || word != "row" || row != v) return false;
    std::string rest;
    std::getline(in, rest);
    std::uint8_t* yuyv = image->yuyv.data() + static_cast<std::size_t>(v) * w * 2;
    std::uint8_t* labels = image->labels.data() + static_cast<std::size_t>(v) * w;
    if (rest == " same" && v > 0) {
      std::copy(yuyv - 2 * w, yuyv, yuyv);
      std::copy(labels - w, labels, labels);
      continue;
    }
    if (!rest.empty()) return false;
    if (!readRuns(in, labels, width, 1) || !readRuns(in, yuyv, width, 2) || !readRuns(in, yuyv + 1, width / 2, 4) ||
        !readRuns(in, yuyv + 3, width / 2, 4))
      return false;
  }
  return static_cast<bool>(in);
}

// The tolerance: a rendered pixel may differ from the golden image only where one of the golden
// image's edges moved by a pixel, that is where it shows what one of its four neighbours shows in
// the golden image (label, Y, and its pair's U and V), and at most this many pixels per image.
// Anything else, one wrong pixel included, fails. An edge moves with the last bit of a ray (libm's
// cosine, a reordered sum): its pixels' rays graze a cell's border or a solid's silhouette.
constexpr int kMovedEdgePixels = 40;

struct Comparison {
  int moved = 0;  // pixels that show a golden neighbour's value
  int wrong = 0;  // pixels beyond the tolerance
  int firstWrongU = -1;
  int firstWrongV = -1;
};

Comparison compareWithGolden(const Image& golden, const Image& image) {
  const auto value = [](const Image& f, int u, int v) {
    const auto at = static_cast<std::size_t>(v * f.width + u);
    const std::size_t pair = at * 2 & ~std::size_t{3};
    return std::array<std::uint8_t, 4>{f.labels[at], f.yuyv[at * 2], f.yuyv[pair + 1], f.yuyv[pair + 3]};
  };
  Comparison c;
  for (int v = 0; v < golden.height; ++v)
    for (int u = 0; u < golden.width; ++u) {
      const auto seen = value(image, u, v);
      if (seen == value(golden, u, v)) continue;
      bool moved = false;
      for (const auto& [du, dv] : {std::array{-1, 0}, std::array{1, 0}, std::array{0, -1}, std::array{0, 1}}) {
        const int nu = u + du, nv = v + dv;
        moved =
            moved || (nu >= 0 && nv >= 0 && nu < golden.width && nv < golden.height && seen == value(golden, nu, nv));
      }
      if (moved) {
        ++c.moved;
        continue;
      }
      if (c.wrong++ == 0) c.firstWrongU = u, c.firstWrongV = v;
    }
  return c;
}
}  // namespace

TEST(RendererGolden, MatchViewsMatchTheStoredImages) {
  const FieldModel field = loadField(defaultFieldPath());
  if (std::getenv("TROT_WRITE_GOLDEN") != nullptr) {
    std::ofstream out(goldenPath());
    out << "# Golden images of the simulator's renderer, for tests/unit/sim/renderer_reference_test.cpp,\n"
           "# written by it with TROT_WRITE_GOLDEN=1 set. The format: README.md beside this file.\n"
        << kGoldenFormat << '\n';
    for (const GoldenView& view : kGoldenViews) writeGolden(out, view.name, renderGolden(field, view));
    GTEST_SKIP() << "wrote " << goldenPath();
  }
  std::ifstream in(goldenPath());
  std::string header;
  while (std::getline(in, header) && header.starts_with('#')) {
  }
  ASSERT_EQ(header, kGoldenFormat) << goldenPath();
  int images = 0;
  std::string name;
  std::optional<Image> golden;
  for (const GoldenView& view : kGoldenViews) {
    SCOPED_TRACE(view.name);
    ASSERT_TRUE(readGolden(in, name, golden));
    ASSERT_EQ(name, view.name);
    const Image image = renderGolden(field, view);
    ASSERT_EQ(image.width, golden->width);
    ASSERT_EQ(image.height, golden->height);
    const Comparison c = compareWithGolden(*golden, image);
    EXPECT_EQ(c.wrong, 0) << "first at (" << c.firstWrongU << ", " << c.firstWrongV << ")";
    EXPECT_LE(c.moved, kMovedEdgePixels);
    ASSERT_EQ(image.visible.count, golden->visible.count);
    for (int i = 0; i < image.visible.count; ++i) {
      const VisibleObject& a = image.visible.objects[static_cast<std::size_t>(i)];
      const VisibleObject& b = golden->visible.objects[static_cast<std::size_t>(i)];
      EXPECT_EQ(a.kind, b.kind);
      EXPECT_EQ(a.index, b.index);
      EXPECT_LE(std::abs(a.pixels - b.pixels), c.moved);
      EXPECT_NEAR(a.u, b.u, 1e-9);
      EXPECT_NEAR(a.v, b.v, 1e-9);
    }
    ++images;
  }
  EXPECT_EQ(images, static_cast<int>(std::size(kGoldenViews)));
}

TEST(RendererGolden, ToleranceTakesMovedEdgesButNoWrongPixel) {
  const FieldModel field = loadField(defaultFieldPath());
  const Image golden = renderGolden(field, kGoldenViews[0]);
  EXPECT_EQ(compareWithGolden(golden, golden).wrong, 0);
  // A row showing the row above it: every pixel that changed shows its upper neighbour's value,
  // as where edges moved down by a pixel.
  const int v = golden.height / 2;
  Image moved = golden;
  const auto row = static_cast<std::size_t>(v * golden.width);
  std::copy_n(golden.labels.begin() + static_cast<std::ptrdiff_t>(row - static_cast<std::size_t>(golden.width)),
              golden.width, moved.labels.begin() + static_cast<std::ptrdiff_t>(row));
  std::copy_n(golden.yuyv.begin() + static_cast<std::ptrdiff_t>(2 * (row - static_cast<std::size_t>(golden.width))),
              2 * golden.width, moved.yuyv.begin() + static_cast<std::ptrdiff_t>(2 * row));
  const Comparison m = compareWithGolden(golden, moved);
  EXPECT_EQ(m.wrong, 0);
  EXPECT_GT(m.moved, 0);
  // One pixel of the carpet one level of Y brighter than any neighbour shows: wrong.
  Image off = golden;
  bool changed = false;
  for (int y = golden.height - 2; y > 0 && !changed; --y)
    for (int x = 1; x + 1 < golden.width && !changed; ++x) {
      const int luma = golden.luma(x, y) + 1;
      if (golden.label(x, y) != static_cast<std::uint8_t>(SymbolicColor::Green) || golden.luma(x - 1, y) == luma ||
          golden.luma(x + 1, y) == luma || golden.luma(x, y - 1) == luma || golden.luma(x, y + 1) == luma)
        continue;
      off.yuyv[static_cast<std::size_t>(y * golden.width + x) * 2] = static_cast<std::uint8_t>(luma);
      changed = true;
      const Comparison c = compareWithGolden(golden, off);
      EXPECT_EQ(c.wrong, 1);
      EXPECT_EQ(c.firstWrongU, x);
      EXPECT_EQ(c.firstWrongV, y);
    }
  EXPECT_TRUE(changed);
}

// ---- The ray and shading maths, pixel by pixel --------------------------------------------

TEST(RendererReference, CarpetAndBallPixelByPixel) {
  const FieldModel field = loadField(defaultFieldPath());
  const reference::PixelReference maths(field, RenderOptions{}.lightingVariation);
  struct View {
    double x, y, z, yaw, pitch;
    std::optional<reference::V3> ball;
  };
  // Views with nothing but the carpet (and the ball) in them: over the centre circle, a penalty
  // area's lines, the carpet's edge with the floor beyond, along the field to the horizon.
  const double r = field.ballDiameter / 2.0;
  const View views[] = {{0, 0, 250, 0.0, 1.2, std::nullopt},
                        {-300, 100, 250, 0.3, 0.6, reference::V3{100, 150, r}},
                        {-1600, -400, 250, 3.0, 0.9, std::nullopt},
                        {800, 1200, 250, 1.9, 0.35, reference::V3{700, 1650, r}},
                        {500, -300, 250, -0.2, 0.9, reference::V3{620, -320, r}}};
  for (const View& view : views) {
    const CameraView camera = cameraLookingAt(view.x, view.y, view.z, view.yaw, view.pitch);
    Scene scene;
    scene.ballX = view.ball ? (*view.ball)[0] : -20000.0;
    scene.ballY = view.ball ? (*view.ball)[1] : 0.0;
    for (const bool blur : {false, true}) {
      SCOPED_TRACE(testing::Message() << "camera " << view.x << "," << view.y << " yaw " << view.yaw << " blur "
                                      << blur);
      Renderer renderer(field, noiseless(blur), 5);
      Image image(camera), expected(camera);
      reference::render(renderer, scene, camera, image);
      std::vector<std::uint8_t> ambiguous;
      reference::renderCarpetAndBall(maths, camera, view.ball, blur, expected, ambiguous);
      // Nothing but the ball is in view, so the reference draws all there is.
      ASSERT_EQ(image.visible.count, view.ball ? 1 : 0)
          << "first in view: kind " << static_cast<int>(image.visible.objects[0].kind) << " index "
          << image.visible.objects[0].index;
      int undecided = 0, labelWrong = 0, lumaWrong = 0, chromaWrong = 0;
      for (int v = 0; v < image.height; ++v)
        for (int u = 0; u < image.width; ++u) {
          const auto at = static_cast<std::size_t>(v * image.width + u);
          // Blurred, Y mixes the row's neighbours; U and V mix the pixel pair.
          const bool neighbours = ambiguous[at] != 0 || (u > 0 && ambiguous[at - 1] != 0) ||
                                  (u + 1 < image.width && ambiguous[at + 1] != 0);
          const bool pair = ambiguous[at] != 0 || ambiguous[at ^ 1U] != 0;
          undecided += ambiguous[at];
          if (ambiguous[at] == 0) labelWrong += image.labels[at] != expected.labels[at];
          if (!(blur ? neighbours : ambiguous[at] != 0)) lumaWrong += image.yuyv[2 * at] != expected.yuyv[2 * at];
          if (!pair) chromaWrong += image.yuyv[2 * at + 1] != expected.yuyv[2 * at + 1];
        }
      EXPECT_EQ(labelWrong, 0);
      EXPECT_EQ(lumaWrong, 0);
      EXPECT_EQ(chromaWrong, 0);
      EXPECT_LT(undecided, image.width * image.height / 50) << "too few pixels decided to test the maths";
      if (view.ball) {
        EXPECT_GT(image.visible.objects[0].pixels, 50);
      }
    }
  }
}
