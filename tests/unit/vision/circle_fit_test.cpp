// The robust circle fit of the ball's edge points: exact on a circle, unmoved by strays, and it
// refuses what spans no circle.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "trot/vision/recognition.hpp"

namespace trot::vision {
namespace {
constexpr float kPi = std::numbers::pi_v<float>;

std::vector<Vec2> arc(float cx, float cy, float r, float from, float to, int n) {
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i) {
    const float a = from + (to - from) * static_cast<float>(i) / static_cast<float>(n - 1);
    points.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return points;
}

TEST(CircleFit, ExactOnAWholeCircleAndOnAnArc) {
  Circle c;
  const auto whole = arc(40.0F, 30.0F, 9.0F, 0.0F, 2.0F * kPi * 0.97F, 40);
  ASSERT_TRUE(fitCircle(whole.data(), whole.size(), 1.0F, c));
  EXPECT_NEAR(c.cx, 40.0F, 1e-3F);
  EXPECT_NEAR(c.cy, 30.0F, 1e-3F);
  EXPECT_NEAR(c.radius, 9.0F, 1e-3F);
  const auto third = arc(-5.0F, 100.0F, 20.0F, -0.6F, 0.9F, 25);  // a ball cut by the image edge
  ASSERT_TRUE(fitCircle(third.data(), third.size(), 1.0F, c));
  EXPECT_NEAR(c.cx, -5.0F, 1e-2F);
  EXPECT_NEAR(c.radius, 20.0F, 1e-2F);
}

TEST(CircleFit, StraysDoNotMoveIt) {
  auto points = arc(50.0F, 50.0F, 6.0F, 0.0F, 2.0F * kPi * 0.95F, 30);
  // A fifth of the points are strays: noise pixels two to four pixels off the edge.
  for (int i = 0; i < 6; ++i) points.push_back({58.0F + static_cast<float>(i % 3), 48.0F + static_cast<float>(i)});
  Circle c;
  ASSERT_TRUE(fitCircle(points.data(), points.size(), 1.0F, c));
  EXPECT_NEAR(c.cx, 50.0F, 0.05F);
  EXPECT_NEAR(c.cy, 50.0F, 0.05F);
  EXPECT_NEAR(c.radius, 6.0F, 0.05F);
  // Plain least squares over every point would be pulled off by them.
  Circle all;
  ASSERT_TRUE(fitCircle(points.data(), points.size(), 100.0F, all));
  EXPECT_GT(std::abs(all.radius - 6.0F) + std::abs(all.cx - 50.0F), 0.3F);
}

TEST(CircleFit, NoisyPixelEdgesGiveTheRadiusToAFewPerCent) {
  // Run ends of a digital disc (pixel centres within r), as the ball's blob gives them.
  std::vector<Vec2> points;
  const float cx = 100.3F, cy = 60.6F, r = 7.4F;
  for (int y = 50; y <= 72; ++y) {
    int x0 = 1000, x1 = -1000;
    for (int x = 85; x <= 115; ++x)
      if (std::hypot(static_cast<float>(x) - cx, static_cast<float>(y) - cy) <= r)
        x0 = std::min(x0, x), x1 = std::max(x1, x);
    if (x0 > x1) continue;
    points.push_back({static_cast<float>(x0) - 0.5F, static_cast<float>(y)});
    points.push_back({static_cast<float>(x1) + 0.5F, static_cast<float>(y)});
  }
  Circle c;
  ASSERT_TRUE(fitCircle(points.data(), points.size(), 1.0F, c));
  EXPECT_NEAR(c.radius, r, 0.05F * r);
  EXPECT_NEAR(c.cx, cx, 0.3F);
  EXPECT_NEAR(c.cy, cy, 0.3F);
}

TEST(CircleFit, RefusesTooFewOrCollinearPoints) {
  Circle c;
  const auto few = arc(0.0F, 0.0F, 5.0F, 0.0F, 3.0F, 4);
  EXPECT_FALSE(fitCircle(few.data(), few.size(), 1.0F, c));
  std::vector<Vec2> line;
  for (int i = 0; i < 20; ++i) line.push_back({static_cast<float>(i), 2.0F * static_cast<float>(i)});
  EXPECT_FALSE(fitCircle(line.data(), line.size(), 1.0F, c));
}
}  // namespace
}  // namespace trot::vision
