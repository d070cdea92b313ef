// The renderer puts the ball where projection says, labels what it draws, and is deterministic;
// and the image properties the vision relies on (lighting over the field, ball shading, noise,
// blur).
#include "trot/sim/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "reference_renderer.hpp"

using namespace trot;
using namespace trot::sim;
using reference::Image;

namespace {
// The ball alone at (x, y) on the field, seen by `camera`, and the pixel its centre projects to.
struct BallView {
  Image image;
  double u = 0.0;
  double v = 0.0;
  bool projected = false;
};
BallView renderBall(Renderer& renderer, const FieldModel& field, double x, double y, const CameraView& camera) {
  Scene scene;
  scene.ballX = x;
  scene.ballY = y;
  BallView view{Image(camera)};
  reference::render(renderer, scene, camera, view.image);
  view.projected = project(camera, {x, y, field.ballDiameter / 2.0}, view.u, view.v);
  return view;
}

double meanY(const Image& f, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++n) sum += f.luma(x, y);
  return sum / n;
}

}  // namespace

TEST(Renderer, BallAppearsAtProjectedPixel) {
  const FieldModel field = loadField(defaultFieldPath());
  Renderer renderer(field, RenderOptions{}, 7);
  const BallView view = renderBall(renderer, field, 600.0, 100.0, cameraLookingAt(0.0, 0.0, 250.0, 0.0, 0.35));
  ASSERT_TRUE(view.projected);
  const Image& f = view.image;
  const double u = view.u, v = view.v;
  // Centroid of the orange labels.
  double su = 0.0, sv = 0.0;
  int n = 0;
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 208; ++x)
      if (f.labels[static_cast<std::size_t>(y * 208 + x)] == static_cast<std::uint8_t>(SymbolicColor::Orange)) {
        su += x + 0.5;
        sv += y + 0.5;
        ++n;
      }
  ASSERT_GT(n, 20);
  EXPECT_NEAR(su / n, u, 1.0);
  EXPECT_NEAR(sv / n, v, 1.0);
  ASSERT_GE(f.visible.count, 1);
  EXPECT_EQ(f.visible.objects[0].kind, ObjectKind::Ball);
  EXPECT_EQ(f.visible.objects[0].pixels, n);
  EXPECT_NEAR(f.visible.objects[0].u, u, 1e-9);
  // The ball's pixels are orange in YUV too: V well above U.
  const std::size_t at = (static_cast<std::size_t>(v) * 208 + (static_cast<std::size_t>(u) & ~std::size_t{1})) * 2;
  EXPECT_GT(f.yuyv[at + 3], f.yuyv[at + 1] + 40);
}

TEST(Renderer, SeesGoalAndCarpetAndLines) {
  const FieldModel field = loadField(defaultFieldPath());
  Renderer renderer(field, RenderOptions{}, 7);
  Scene scene;
  scene.ballX = -2000.0;  // behind the camera
  const CameraView camera = cameraLookingAt(1500.0, 0.0, 250.0, 0.0, 0.1);
  Image f(camera);
  reference::render(renderer, scene, camera, f);
  std::array<int, 10> counts{};
  for (auto l : f.labels) ++counts[l];
  EXPECT_GT(counts[static_cast<std::size_t>(SymbolicColor::Yellow)], 200);
  EXPECT_GT(counts[static_cast<std::size_t>(SymbolicColor::Green)], 2000);
  EXPECT_GT(counts[static_cast<std::size_t>(SymbolicColor::White)], 50);
  EXPECT_EQ(counts[static_cast<std::size_t>(SymbolicColor::Orange)], 0);
  bool goal = false;
  for (int i = 0; i < f.visible.count; ++i)
    goal |= f.visible.objects[static_cast<std::size_t>(i)].kind == ObjectKind::Goal;
  EXPECT_TRUE(goal);
}

TEST(Renderer, RobotsWearTheirUniformAndSameSeedSameImage) {
  const FieldModel field = loadField(defaultFieldPath());
  Scene scene;
  scene.robots[0] = SceneRobot{800.0, 0.0, 0.0, Uniform::Blue, true};
  const CameraView camera = cameraLookingAt(0.0, 0.0, 250.0, 0.0, 0.2);
  Image a(camera), b(camera);
  Renderer ra(field, RenderOptions{}, 3), rb(field, RenderOptions{}, 3);
  reference::render(ra, scene, camera, a);
  reference::render(rb, scene, camera, b);
  EXPECT_EQ(a.yuyv, b.yuyv);
  int blue = 0;
  for (auto l : a.labels) blue += l == static_cast<std::uint8_t>(SymbolicColor::DarkBlue);
  EXPECT_GT(blue, 100);
}

TEST(Renderer, LightingNoiseBlurAndBallShading) {
  const FieldModel field = loadField(defaultFieldPath());
  Scene empty;
  empty.ballX = -5000.0;
  const CameraView down = cameraLookingAt(500.0, 1000.0, 250.0, 0.0, 1.5);
  Image centre(down), corner(down);
  Renderer r(field, RenderOptions{}, 9);
  // Straight down at the carpet (away from lines): in the middle of a half, and near a corner.
  reference::render(r, empty, down, centre);
  reference::render(r, empty, cameraLookingAt(2600.0, 1650.0, 250.0, 0.0, 1.5), corner);
  EXPECT_GT(meanY(centre, 80, 60, 128, 100),
            meanY(corner, 80, 60, 128, 100) + 4.0);  // the hall is darker at the corner

  // Noise on a flat patch, and blur: Y[u] is (Y[u-1] + 2 Y[u] + Y[u+1] + 2) / 4 of the raw values,
  // so without blur neighbouring pixels differ more.
  RenderOptions sharp;
  sharp.blur = false;
  Renderer rs(field, sharp, 9);
  Image raw(down);
  reference::render(rs, empty, cameraLookingAt(1300.0, 900.0, 250.0, 0.0, 1.5), raw);
  auto roughness = [](const Image& f) {
    double s = 0.0;
    for (int y = 60; y < 100; ++y)
      for (int x = 80; x < 128; ++x) s += std::abs(f.luma(x, y) - f.luma(x + 1, y));
    return s / (40 * 48);
  };
  EXPECT_GT(roughness(raw), 1.0);  // noise: Y +-4
  EXPECT_LT(roughness(centre), roughness(raw));

  // The ball is lit from above: its upper half is brighter than its lower half.
  const BallView view = renderBall(r, field, 500.0, 0.0, cameraLookingAt(0.0, 0.0, 250.0, 0.0, 0.45));
  ASSERT_TRUE(view.projected);
  const Image& ball = view.image;
  const double v = view.v;
  double top = 0.0, bottom = 0.0;
  int nt = 0, nb = 0;
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 208; ++x) {
      if (ball.label(x, y) != static_cast<std::uint8_t>(SymbolicColor::Orange)) continue;
      const double value = ball.luma(x, y);
      if (y + 0.5 < v - 3) top += value, ++nt;
      if (y + 0.5 > v + 3) bottom += value, ++nb;
    }
  ASSERT_GT(nt, 10);
  ASSERT_GT(nb, 10);
  EXPECT_GT(top / nt, bottom / nb + 10.0);
}

// A camera that stands still reuses the ground it traced: the frames are the same pixels, labels
// and objects as a renderer that traces every frame (same seed), while the ball, a robot and then
// the camera itself move; and the reuse does happen. A sky-sideways view covers the rows above
// the horizon, traced in one go.
TEST(Renderer, StillCameraReusesItsGroundExactly) {
  const FieldModel field = loadField(defaultFieldPath());
  RenderOptions traceAll;
  traceAll.reuseStillGround = false;
  Renderer reusing(field, RenderOptions{}, 9), tracing(field, traceAll, 9);
  const CameraView still = cameraLookingAt(-300.0, -250.0, 250.0, 0.0, 0.2);
  const CameraView sky = cameraLookingAt(0.0, 0.0, 250.0, 1.57, -0.2);
  const CameraView views[] = {still, still, still, still, sky, sky, sky, still, still, still, still};
  Scene scene;
  scene.robots[0] = SceneRobot{700.0, -100.0, 0.3, Uniform::Red, true};
  int frame = 0;
  for (const CameraView& camera : views) {
    scene.ballX = 300.0 + 40.0 * frame;
    scene.ballY = -150.0 + 25.0 * frame;
    scene.robots[0].x = 700.0 - 30.0 * frame;
    Image a(camera), b(camera);
    reference::render(reusing, scene, camera, a);
    reference::render(tracing, scene, camera, b);
    EXPECT_EQ(a.yuyv, b.yuyv) << "frame " << frame;
    EXPECT_EQ(a.labels, b.labels) << "frame " << frame;
    ASSERT_EQ(a.visible.count, b.visible.count) << "frame " << frame;
    for (int i = 0; i < a.visible.count; ++i)
      EXPECT_EQ(a.visible.objects[static_cast<std::size_t>(i)].pixels,
                b.visible.objects[static_cast<std::size_t>(i)].pixels);
    ++frame;
  }
  // The third and later frames of each still run reuse: frames 2, 3, 6, 9 and 10.
  EXPECT_EQ(reusing.groundReuses(), 5U);
  EXPECT_EQ(tracing.groundReuses(), 0U);
}
