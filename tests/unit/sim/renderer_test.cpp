// The renderer puts the ball where projection says, labels what it draws, and is deterministic.
#include "trot/sim/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "reference_renderer.hpp"

using namespace trot;
using namespace trot::sim;
using reference::Image;

TEST(Renderer, BallAppearsAtProjectedPixel) {
  const FieldModel field = loadField(defaultFieldPath());
  Renderer renderer(field, RenderOptions{}, 7);
  Scene scene;
  scene.ballX = 600.0;
  scene.ballY = 100.0;
  const CameraView camera = cameraLookingAt(0.0, 0.0, 250.0, 0.0, 0.35);
  Image f(camera);
  reference::render(renderer, scene, camera, f);
  double u = 0.0, v = 0.0;
  ASSERT_TRUE(project(camera, {600.0, 100.0, 40.0}, u, v));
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
