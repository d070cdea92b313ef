// The per-row renderer against the per-pixel reference it replaced
// (tests/support/reference_renderer.hpp): the same labels and visible objects from a spread of
// poses, and the image properties the vision relies on (lighting over the field, ball shading,
// noise, blur).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "reference_renderer.hpp"
#include "trot/sim/referee.hpp"
#include "trot/sim/renderer.hpp"
#include "trot/sim/world.hpp"

using namespace trot;
using namespace trot::sim;

namespace {
struct Frame {
  std::vector<std::uint8_t> yuyv = std::vector<std::uint8_t>(208 * 160 * 2);
  std::vector<std::uint8_t> labels = std::vector<std::uint8_t>(208 * 160);
  VisibleObjects visible;
};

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

double meanY(const Frame& f, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++n) sum += f.yuyv[static_cast<std::size_t>(y * 208 + x) * 2];
  return sum / n;
}
}  // namespace

TEST(RendererReference, SameLabelsAndObjectsAsThePerPixelRenderer) {
  const FieldModel field = loadField(defaultFieldPath());
  const Scene scene = matchScene(field, 3);
  struct Pose {
    double x, y, z, yaw, pitch;
  };
  // Cameras stand where a robot's head can be: not inside another robot's body (blue's player 4
  // waits at (-405, 0) for the kick-off).
  const Pose poses[] = {{-300, -250, 250, 0.0, 0.2},      {0, 0, 250, 0.0, 0.6},         {1500, 0, 250, 0.0, 0.1},
                        {-2000, 1200, 200, -0.6, 0.3}, {2200, -1500, 260, 2.5, 0.15}, {0, 0, 250, 1.57, -0.2},
                        {-600, 50, 120, 0.05, 0.5},    {2600, 0, 250, 3.14, 0.05}};
  // And a scene with robots beside and just behind the camera (their boxes cross the near plane).
  Scene close = scene;
  close.robots[8] = SceneRobot{-250.0, 160.0, 0.4, Uniform::Blue, true};
  close.robots[9] = SceneRobot{-420.0, -120.0, -0.3, Uniform::Red, true};
  for (const Pose& p : poses) {
    SCOPED_TRACE(testing::Message() << "pose " << p.x << "," << p.y << " yaw " << p.yaw << " pitch " << p.pitch);
    const CameraView camera = cameraLookingAt(p.x, p.y, p.z, p.yaw, p.pitch);
    Renderer fast(field, RenderOptions{}, 5);
    reference::ReferenceRenderer slow(field, RenderOptions{}, 5);
    for (const Scene* sc : std::array<const Scene*, 2>{&scene, &close}) {
      Frame a, b;
      fast.render(*sc, camera, a.yuyv.data(), a.labels.data(), a.visible);
      slow.render(*sc, camera, b.yuyv.data(), b.labels.data(), b.visible);
      int differ = 0;
      for (std::size_t i = 0; i < a.labels.size(); ++i) differ += a.labels[i] != b.labels[i];
      // Rounding at cell and silhouette edges may flip a few pixels, no more.
      EXPECT_LE(differ, static_cast<int>(a.labels.size() / 500)) << differ << " labels differ";
      ASSERT_EQ(a.visible.count, b.visible.count);
      for (int i = 0; i < a.visible.count; ++i) {
        const auto& x = a.visible.objects[static_cast<std::size_t>(i)];
        const auto& y = b.visible.objects[static_cast<std::size_t>(i)];
        EXPECT_EQ(x.kind, y.kind);
        EXPECT_EQ(x.index, y.index);
        EXPECT_NEAR(x.pixels, y.pixels, 2 + y.pixels / 100);
        EXPECT_DOUBLE_EQ(x.u, y.u);
      }
      // Same colours: mean Y, U and V of the frames agree within the noise.
      double dy = 0.0, du = 0.0;
      for (std::size_t i = 0; i < a.yuyv.size(); i += 2) dy += a.yuyv[i] - b.yuyv[i];
      for (std::size_t i = 1; i < a.yuyv.size(); i += 2) du += a.yuyv[i] - b.yuyv[i];
      EXPECT_LT(std::abs(dy) / (208 * 160), 0.6);
      EXPECT_LT(std::abs(du) / (208 * 160), 0.6) << "signed " << du / (208 * 160) << " y " << dy / (208 * 160);
    }
  }
}

TEST(RendererReference, LightingNoiseBlurAndBallShading) {
  const FieldModel field = loadField(defaultFieldPath());
  Scene empty;
  empty.ballX = -5000.0;
  Frame centre, corner;
  Renderer r(field, RenderOptions{}, 9);
  // Straight down at the carpet (away from lines): in the middle of a half, and near a corner.
  r.render(empty, cameraLookingAt(500.0, 1000.0, 250.0, 0.0, 1.5), centre.yuyv.data(), centre.labels.data(),
           centre.visible);
  r.render(empty, cameraLookingAt(2600.0, 1650.0, 250.0, 0.0, 1.5), corner.yuyv.data(), corner.labels.data(),
           corner.visible);
  EXPECT_GT(meanY(centre, 80, 60, 128, 100),
            meanY(corner, 80, 60, 128, 100) + 4.0);  // the hall is darker at the corner

  // Noise on a flat patch, and blur: Y[u] is (Y[u-1] + 2 Y[u] + Y[u+1] + 2) / 4 of the raw values,
  // so without blur neighbouring pixels differ more.
  RenderOptions sharp;
  sharp.blur = false;
  Renderer rs(field, sharp, 9);
  Frame raw;
  rs.render(empty, cameraLookingAt(1300.0, 900.0, 250.0, 0.0, 1.5), raw.yuyv.data(), raw.labels.data(), raw.visible);
  auto roughness = [](const Frame& f) {
    double s = 0.0;
    for (int y = 60; y < 100; ++y)
      for (int x = 80; x < 128; ++x)
        s += std::abs(f.yuyv[static_cast<std::size_t>(y * 208 + x) * 2] -
                      f.yuyv[static_cast<std::size_t>(y * 208 + x + 1) * 2]);
    return s / (40 * 48);
  };
  EXPECT_GT(roughness(raw), 1.0);  // noise: Y +-4
  EXPECT_LT(roughness(centre), roughness(raw));

  // The ball is lit from above: its upper half is brighter than its lower half.
  Scene scene;
  scene.ballX = 500.0;
  scene.ballY = 0.0;
  const CameraView camera = cameraLookingAt(0.0, 0.0, 250.0, 0.0, 0.45);
  Frame ball;
  r.render(scene, camera, ball.yuyv.data(), ball.labels.data(), ball.visible);
  double u = 0.0, v = 0.0;
  ASSERT_TRUE(project(camera, {500.0, 0.0, field.ballDiameter / 2.0}, u, v));
  double top = 0.0, bottom = 0.0;
  int nt = 0, nb = 0;
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 208; ++x) {
      if (ball.labels[static_cast<std::size_t>(y * 208 + x)] != static_cast<std::uint8_t>(SymbolicColor::Orange))
        continue;
      const double value = ball.yuyv[static_cast<std::size_t>(y * 208 + x) * 2];
      if (y + 0.5 < v - 3) top += value, ++nt;
      if (y + 0.5 > v + 3) bottom += value, ++nb;
    }
  ASSERT_GT(nt, 10);
  ASSERT_GT(nb, 10);
  EXPECT_GT(top / nt, bottom / nb + 10.0);
}
