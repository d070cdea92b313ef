#include "trot/vision/recognition.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "vision_test_support.hpp"

namespace trot::vision {
namespace {
using testing::TestImage;
constexpr float kPi = std::numbers::pi_v<float>;

// A level camera 250 mm above the ground on a 208 x 160 image.
struct Scene {
  CameraModel camera{CameraIntrinsics{}, cameraPoseFromAngles(250.0F, 0.0F, 0.0F)};
  ColorTable table = testing::paletteTable();
  TestImage image{208, 160, SymbolicColor::None};
  Segmenter segmenter;
  Recognizer recognizer;
  VisionResult result;

  Scene() { carpet(); }
  // Green below the horizon, nothing (sky) above it.
  void carpet() {
    const int horizon = static_cast<int>(camera.horizonRow(104.0F));
    image.rect(0, horizon + 1, image.width - 1, image.height - 1, SymbolicColor::Green);
  }
  // Image position and (about) the pixel radius of a ball lying at (x, y) in the robot frame.
  bool ballAt(float x, float y, float& px, float& py, float& radiusPx) {
    if (!camera.project(Eigen::Vector3f(x, y, 40.0F), px, py)) return false;
    const float distance = (Eigen::Vector3f(x, y, 40.0F) - camera.position()).norm();
    radiusPx = std::tan(std::asin(40.0F / distance)) * camera.fx();
    return true;
  }
  // The ball as the camera sees it: every pixel whose ray meets the sphere (off the optical axis
  // its image is stretched, as in the simulator's renderer and a real lens).
  void drawBall(float x, float y, SymbolicColor color = SymbolicColor::Orange) {
    const Eigen::Vector3f centre(x, y, 40.0F);
    const Eigen::Vector3f oc = camera.position() - centre;
    for (int row = 0; row < image.height; ++row)
      for (int col = 0; col < image.width; ++col) {
        const Eigen::Vector3f d = camera.ray(static_cast<float>(col), static_cast<float>(row));
        const float b = oc.dot(d);
        if (b < 0.0F && b * b - (oc.squaredNorm() - 40.0F * 40.0F) >= 0.0F) image.set(col, row, color);
      }
  }
  // Rows of heights z at ground distance d, straight ahead.
  float rowAt(float d, float z) {
    float px = 0.0F, py = 0.0F;
    EXPECT_TRUE(camera.project(Eigen::Vector3f(d, 0.0F, z), px, py));
    return py;
  }
  float halfWidthPx(float d, float halfMm) { return halfMm / d * camera.fx(); }
  void drawBeacon(float d, float y, SymbolicColor top, SymbolicColor bottom, bool white = true, int shift = 0) {
    float px = 0.0F, py = 0.0F;
    ASSERT_TRUE(camera.project(Eigen::Vector3f(d, y, 300.0F), px, py));
    const int x0 = static_cast<int>(px - halfWidthPx(d, 50.0F));
    const int x1 = static_cast<int>(px + halfWidthPx(d, 50.0F));
    const int r400 = static_cast<int>(rowAt(d, 400.0F)) + shift;
    const int r300 = static_cast<int>(rowAt(d, 300.0F)) + shift;
    const int r200 = static_cast<int>(rowAt(d, 200.0F)) + shift;
    const int r0 = static_cast<int>(rowAt(d, 0.0F)) + shift;
    image.rect(x0, r400, x1, r300 - 1, top);
    image.rect(x0, r300, x1, r200 - 1, bottom);
    image.rect(x0, r200, x1, r0, white ? SymbolicColor::White : SymbolicColor::None);
  }
  // A beacon as the camera sees it: every pixel whose ray meets the cylinder (radius 50 mm at
  // (x, y)) is coloured by the height it meets it at, as in the simulator's renderer.
  void drawBeaconCylinder(float x, float y, SymbolicColor top, SymbolicColor bottom) {
    const Eigen::Vector3f c = camera.position();
    for (int row = 0; row < image.height; ++row)
      for (int col = 0; col < image.width; ++col) {
        const Eigen::Vector3f d = camera.ray(static_cast<float>(col) + 0.5F, static_cast<float>(row) + 0.5F);
        const float ox = c.x() - x, oy = c.y() - y;
        const float a = d.x() * d.x() + d.y() * d.y();
        const float b = ox * d.x() + oy * d.y();
        const float disc = b * b - a * (ox * ox + oy * oy - 50.0F * 50.0F);
        if (a <= 0.0F || disc < 0.0F) continue;
        const float hit = (-b - std::sqrt(disc)) / a;
        const float z = c.z() + hit * d.z();
        if (hit <= 0.0F || z < 0.0F || z > 400.0F) continue;
        image.set(col, row, z >= 300.0F ? top : (z >= 200.0F ? bottom : SymbolicColor::White));
      }
  }
  void run() {
    ASSERT_TRUE(segmenter.segment(image.data(), image.width, image.height, table));
    recognizer.recognize(segmenter, image.data(), table, camera, result);
  }
  const DetectedObject* find(ObjectKind kind) const {
    for (const auto& o : result.objects)
      if (o.kind == kind) return &o;
    return nullptr;
  }
};

// No ball in the scene, and the biggest candidate (the first rejection) refused for `why`.
::testing::AssertionResult refusedAs(const Scene& s, BallRejection why) {
  if (s.result.ball.seen) return ::testing::AssertionFailure() << "a ball was seen";
  if (s.result.ballRejections.empty()) return ::testing::AssertionFailure() << "no candidate was refused";
  const BallRejection first = s.result.ballRejections[0];
  if (first != why) {
    return ::testing::AssertionFailure() << "refused as " << static_cast<int>(first) << ", not "
                                         << static_cast<int>(why);
  }
  return ::testing::AssertionSuccess();
}

TEST(Circle, ThroughThreePoints) {
  Circle c;
  ASSERT_TRUE(circleThroughPoints(10.0F, 0.0F, 0.0F, 10.0F, -10.0F, 0.0F, c));
  EXPECT_NEAR(c.cx, 0.0F, 1e-4F);
  EXPECT_NEAR(c.cy, 0.0F, 1e-4F);
  EXPECT_NEAR(c.radius, 10.0F, 1e-4F);
  ASSERT_TRUE(circleThroughPoints(3.0F + 5.0F * std::cos(0.3F), 4.0F + 5.0F * std::sin(0.3F),
                                  3.0F + 5.0F * std::cos(2.0F), 4.0F + 5.0F * std::sin(2.0F),
                                  3.0F + 5.0F * std::cos(4.0F), 4.0F + 5.0F * std::sin(4.0F), c));
  EXPECT_NEAR(c.cx, 3.0F, 1e-3F);
  EXPECT_NEAR(c.cy, 4.0F, 1e-3F);
  EXPECT_NEAR(c.radius, 5.0F, 1e-3F);
  EXPECT_FALSE(circleThroughPoints(0.0F, 0.0F, 1.0F, 1.0F, 2.0F, 2.0F, c));
  EXPECT_FALSE(circleThroughPoints(1.0F, 1.0F, 1.0F, 1.0F, 5.0F, 2.0F, c));
}

TEST(Ball, WholeBallOnGreenGivesDistanceAndBearing) {
  Scene s;
  s.drawBall(800.0F, 150.0F);
  s.run();
  ASSERT_TRUE(s.result.ball.seen);
  const float trueDistance = std::hypot(800.0F, 150.0F);
  EXPECT_NEAR(s.result.ball.distanceMm, trueDistance, 0.06F * trueDistance);
  EXPECT_NEAR(s.result.ball.bearing, std::atan2(150.0F, 800.0F), 0.02F);
  EXPECT_GT(s.result.ball.distanceSigmaMm, 0.0F);
  const DetectedObject* ball = s.find(ObjectKind::Ball);
  ASSERT_NE(ball, nullptr);
  EXPECT_FALSE(ball->threePointCircle);
}

// The defect behind a 14 % median distance error: diameter / focal length is the angle only on
// the optical axis. Near the image corner the ball's image is up to a quarter larger.
TEST(Ball, DistanceHoldsAwayFromTheOpticalAxis) {
  for (const float tiltDeg : {0.0F, 15.0F, 30.0F}) {
    for (const float bearingDeg : {0.0F, 15.0F, 24.0F}) {
      for (const float d : {400.0F, 900.0F, 1800.0F}) {
        Scene s;
        s.camera = CameraModel(CameraIntrinsics{}, cameraPoseFromAngles(250.0F, tiltDeg * kPi / 180.0F, 0.0F));
        s.image.fill(SymbolicColor::Green);
        const float a = bearingDeg * kPi / 180.0F;
        s.drawBall(d * std::cos(a), d * std::sin(a));
        s.run();
        const std::string where =
            "tilt " + std::to_string(tiltDeg) + " bearing " + std::to_string(bearingDeg) + " d " + std::to_string(d);
        float px = 0.0F, py = 0.0F, r = 0.0F;
        if (!s.ballAt(d * std::cos(a), d * std::sin(a), px, py, r) || py - r < 1.0F || py + r > 158.0F)
          continue;  // not wholly in view
        ASSERT_TRUE(s.result.ball.seen) << where;
        // One pixel of diameter, and 3 % beyond.
        EXPECT_NEAR(s.result.ball.distanceMm, d, d * (0.03F + 1.0F / (2.0F * r))) << where;
        EXPECT_NEAR(s.result.ball.bearing, a, 0.02F) << where;
      }
    }
  }
}

TEST(Ball, TooSmallIsRefused) {
  Scene s;
  s.image.disc(100.0F, 130.0F, 2.0F, SymbolicColor::Orange);  // 5 px across, at most 5.05 allowed
  s.run();
  EXPECT_TRUE(refusedAs(s, BallRejection::TooSmall));
}

TEST(Ball, LowFillIsRefused) {
  Scene s;
  for (int k = 0; k < 20; ++k) s.image.rect(60 + k, 100 + k, 61 + k, 100 + k, SymbolicColor::Orange);  // a diagonal
  s.run();
  EXPECT_TRUE(refusedAs(s, BallRejection::LowFill));
}

TEST(Ball, SmallCutAtTheEdgeIsRefused) {
  // The report's rule alone (ballEdgeMinCircleShare 0): over half in view, yet refused.
  RecognitionParameters literal;
  literal.ballEdgeMinCircleShare = 0.0F;
  Scene s;
  s.recognizer = Recognizer(literal);
  s.image.disc(0.0F, 120.0F, 4.5F, SymbolicColor::Orange);  // 6 px wide, 10 px tall: under 10.1 at the edge
  s.run();
  EXPECT_TRUE(refusedAs(s, BallRejection::EdgeTooSmall));
  // The default also takes it: the circle through three edge points shows over half of it.
  Scene d;
  d.image.disc(0.0F, 120.0F, 4.5F, SymbolicColor::Orange);
  d.run();
  ASSERT_TRUE(d.result.ball.seen);
  EXPECT_NEAR(d.result.ball.diameterPx, 9.0F, 1.5F);
}

TEST(Ball, SmallSliverAtTheEdgeIsRefused) {
  Scene s;
  s.image.disc(-2.0F, 120.0F, 4.5F, SymbolicColor::Orange);  // 3 x 9 px: a quarter of the ball in view
  s.run();
  EXPECT_TRUE(refusedAs(s, BallRejection::EdgeTooSmall));
}

TEST(Ball, BetweenYellowAndPinkIsABeaconBoundary) {
  Scene s;
  s.image.rect(90, 60, 110, 69, SymbolicColor::Yellow);
  s.image.disc(100.0F, 76.0F, 6.0F, SymbolicColor::Orange);
  s.image.rect(90, 83, 110, 92, SymbolicColor::Pink);
  s.run();
  EXPECT_TRUE(refusedAs(s, BallRejection::BeaconBoundary));
}

TEST(Ball, SurroundedByRedOrWhiteIsAUniform) {
  for (const SymbolicColor around : {SymbolicColor::Red, SymbolicColor::White}) {
    Scene s;
    s.image.rect(80, 100, 120, 140, around);
    s.image.disc(100.0F, 120.0F, 8.0F, SymbolicColor::Orange);
    s.run();
    EXPECT_TRUE(refusedAs(s, BallRejection::Uniform)) << symbolicColorName(around);
  }
}

TEST(Ball, OnAWhiteLineIsStillABall) {
  Scene s;
  s.image.rect(0, 118, 207, 121, SymbolicColor::White);
  s.image.disc(100.0F, 120.0F, 8.0F, SymbolicColor::Orange);
  s.run();
  EXPECT_TRUE(s.result.ball.seen);
}

TEST(Ball, WithoutGreenAroundIsOffTheField) {
  Scene s;
  s.image.fill(SymbolicColor::None);
  s.image.disc(100.0F, 120.0F, 8.0F, SymbolicColor::Orange);
  s.run();
  EXPECT_TRUE(refusedAs(s, BallRejection::NoGreen));
}

TEST(Ball, BiggestCandidateThatPassesWins) {
  Scene s;
  s.image.rect(20, 90, 70, 93, SymbolicColor::Orange);  // big but thin and sparse: refused
  for (int x = 20; x <= 70; x += 4) s.image.rect(x, 94, x, 140, SymbolicColor::Orange);
  s.image.disc(150.0F, 120.0F, 7.0F, SymbolicColor::Orange);
  s.run();
  ASSERT_TRUE(s.result.ball.seen);
  EXPECT_NEAR(s.result.ball.centerPx.x, 150.0F, 1.0F);
  ASSERT_GE(s.result.ballRejections.size(), 2U);
  EXPECT_EQ(s.result.ballRejections[0], BallRejection::LowFill);
}

TEST(Ball, CutByTheImageEdgeUsesTheThreePointCircle) {
  Scene s;
  // True circle centred outside the image on the left: only a part is in view.
  const float cx = -6.0F, cy = 120.0F, r = 20.0F;
  s.image.disc(cx, cy, r, SymbolicColor::Orange);
  s.run();
  ASSERT_TRUE(s.result.ball.seen);
  const DetectedObject* ball = s.find(ObjectKind::Ball);
  ASSERT_NE(ball, nullptr);
  EXPECT_TRUE(ball->threePointCircle);
  EXPECT_NEAR(s.result.ball.diameterPx, 2.0F * r, 2.5F);
  EXPECT_NEAR(s.result.ball.centerPx.x, cx, 2.0F);
  EXPECT_NEAR(s.result.ball.centerPx.y, cy, 2.0F);
  // The bounding box alone would have said 14 px wide / 40 px tall; the circle keeps the size.
  EXPECT_LT(ball->w, 20);
}

// The false balls of issue 27: strips one or two pixels wide where a pixel pair straddles a
// colour edge, and elongated orange patches, are no ball.
TEST(Ball, AStripAlongAnEdgeIsTooThin) {
  for (const int width : {1, 2}) {
    Scene s;
    s.image.rect(100, 100, 99 + width, 120, SymbolicColor::Orange);
    s.run();
    EXPECT_TRUE(refusedAs(s, BallRejection::TooThin)) << width;
  }
  // The report's rules alone (vision.ball_shape_test off) took such a strip for the ball.
  RecognitionParameters report;
  report.ballShapeTest = false;
  Scene literal;
  literal.recognizer = Recognizer(report);
  literal.image.rect(100, 100, 101, 120, SymbolicColor::Orange);
  literal.run();
  EXPECT_TRUE(literal.result.ball.seen);
  Scene three;  // 3 px is thick enough for the thickness rule; the shape test refuses it
  three.image.rect(100, 100, 102, 120, SymbolicColor::Orange);
  three.run();
  EXPECT_TRUE(refusedAs(three, BallRejection::NotRound));
}

TEST(Ball, AnElongatedOrSparseBlobIsNotRound) {
  Scene wide;
  wide.image.rect(80, 110, 110, 117, SymbolicColor::Orange);  // 31 x 8: aspect 0.26
  wide.run();
  EXPECT_TRUE(refusedAs(wide, BallRejection::NotRound));
  Scene ring;  // a square outline 14 px across, 2 px thick: fill 0.49 passes the report's 0.4
  ring.image.rect(90, 110, 103, 123, SymbolicColor::Orange);
  ring.image.rect(92, 112, 101, 121, SymbolicColor::Green);
  ring.run();
  EXPECT_TRUE(refusedAs(ring, BallRejection::NotRound));
  // The same elongated blob cut by the image edge is not held to the whole-ball shape.
  Scene cut;
  cut.image.disc(-8.0F, 120.0F, 14.0F, SymbolicColor::Orange);  // 6 x 29 in view
  cut.run();
  EXPECT_TRUE(cut.result.ball.seen);
}

TEST(Ball, DiameterFromTheFittedCircleNotTheBox) {
  // A ball with a stray orange pixel pair beside it (hall noise read as orange, joined to the
  // ball): the box grows by two columns, the fitted circle keeps the ball's size (pixel centres
  // within 7 px: 14 px across, where the box of the ball alone says 15).
  Scene s;
  s.image.disc(100.0F, 120.0F, 7.0F, SymbolicColor::Orange);
  s.image.rect(108, 120, 109, 120, SymbolicColor::Orange);
  s.run();
  ASSERT_TRUE(s.result.ball.seen);
  const DetectedObject* ball = s.find(ObjectKind::Ball);
  ASSERT_NE(ball, nullptr);
  EXPECT_EQ(ball->w, 17);  // the box: 15 px of ball and the stray pair
  EXPECT_NEAR(s.result.ball.diameterPx, 14.0F, 0.5F);
  EXPECT_NEAR(s.result.ball.centerPx.x, 100.0F, 0.3F);
}

TEST(Ball, MultiLabelShadeCountsAsOrange) {
  Scene s;
  s.drawBall(600.0F, 0.0F);
  // The lower half of the ball in the orange-and-red shade.
  float px = 0.0F, py = 0.0F, r = 0.0F;
  ASSERT_TRUE(s.ballAt(600.0F, 0.0F, px, py, r));
  for (int y = static_cast<int>(py) + 1; y <= static_cast<int>(py + r); ++y)
    for (int x = static_cast<int>(px - r); x <= static_cast<int>(px + r); ++x)
      if ((static_cast<float>(x) - px) * (static_cast<float>(x) - px) +
              (static_cast<float>(y) - py) * (static_cast<float>(y) - py) <=
          r * r)
        s.image.setLevel(x, y, testing::kOrangeRedLevel);
  s.run();
  ASSERT_TRUE(s.result.ball.seen);
  EXPECT_NEAR(s.result.ball.distanceMm, 600.0F, 40.0F);
  EXPECT_TRUE(s.result.players.players.empty());  // the red shade is not a player
}

TEST(Beacon, PinkOverYellowWithWhiteBelowIsBeaconZero) {
  Scene s;
  s.drawBeacon(1500.0F, 200.0F, SymbolicColor::Pink, SymbolicColor::Yellow);
  s.run();
  ASSERT_EQ(s.result.landmarks.landmarks.size(), 1U);
  const Landmark& l = s.result.landmarks.landmarks[0];
  EXPECT_EQ(l.type, LandmarkType::Beacon);
  EXPECT_EQ(l.id, 0);
  EXPECT_NEAR(l.distanceMm, std::hypot(1500.0F, 200.0F), 0.12F * 1500.0F);
  EXPECT_NEAR(l.bearing, std::atan2(200.0F, 1500.0F), 0.03F);
  // The yellow band is not taken for the yellow goal.
  EXPECT_EQ(s.find(ObjectKind::Goal), nullptr);
}

// A beacon's distance is to its axis, where the field file places it: the bands are seen on the
// beacon's near side, a radius (50 mm) short of the axis; and with the camera rolled (the head
// panned while the neck is tilted) the bands' bounding box is taller than their height, while the
// band centres' distance apart is the same under any roll (docs/results/beacon-distances.md).
TEST(Beacon, DistanceIsToTheAxisUnderAnyRoll) {
  for (const float rollDeg : {0.0F, 10.0F, -20.0F}) {
    for (const float d : {700.0F, 1500.0F, 3000.0F}) {
      for (const float bearingDeg : {0.0F, 12.0F}) {
        Scene s;
        const float roll = rollDeg * kPi / 180.0F;
        CameraPose pose = cameraPoseFromAngles(250.0F, 0.0F, 0.0F);
        // Rolled about the optical axis (x): image up leans towards the left.
        const float cr = std::cos(roll), sr = std::sin(roll);
        pose.rotation = {1, 0, 0, 0, cr, -sr, 0, sr, cr};
        s.camera = CameraModel(CameraIntrinsics{}, pose);
        s.image.fill(SymbolicColor::Green);
        const float a = bearingDeg * kPi / 180.0F;
        s.drawBeaconCylinder(d * std::cos(a), d * std::sin(a), SymbolicColor::Pink, SymbolicColor::Yellow);
        s.run();
        const std::string where =
            "roll " + std::to_string(rollDeg) + " d " + std::to_string(d) + " bearing " + std::to_string(bearingDeg);
        ASSERT_EQ(s.result.landmarks.landmarks.size(), 1U) << where;
        const Landmark& l = s.result.landmarks.landmarks[0];
        // A third of a pixel of the band centres' distance apart, and 1 % beyond.
        const float bandPx = 100.0F / d * s.camera.fx();
        EXPECT_NEAR(l.distanceMm, d, d * (0.01F + 0.35F / bandPx)) << where;
        EXPECT_NEAR(l.bearing, a, 0.01F) << where;
      }
    }
  }
}

TEST(Beacon, ColourOrderNamesTheBeacon) {
  Scene s;
  s.drawBeacon(1500.0F, 0.0F, SymbolicColor::LightBlue, SymbolicColor::Pink);
  s.run();
  ASSERT_EQ(s.result.landmarks.landmarks.size(), 1U);
  EXPECT_EQ(s.result.landmarks.landmarks[0].id, 2);
}

TEST(Beacon, WithoutWhiteBelowIsRefused) {
  Scene s;
  s.drawBeacon(1500.0F, 0.0F, SymbolicColor::Pink, SymbolicColor::Yellow, false);
  s.run();
  EXPECT_TRUE(s.result.landmarks.landmarks.empty());
}

TEST(Beacon, TooHighIsRefused) {
  Scene s;
  const int pair = static_cast<int>(s.rowAt(1500.0F, 200.0F) - s.rowAt(1500.0F, 400.0F));
  s.drawBeacon(1500.0F, 0.0F, SymbolicColor::Pink, SymbolicColor::Yellow, true, -2 * pair);
  s.run();
  EXPECT_TRUE(s.result.landmarks.landmarks.empty());
}

TEST(Beacon, OfTwoDiagonalBeaconsOnlyTheNearerIsKept) {
  Scene s;
  s.drawBeacon(1200.0F, 250.0F, SymbolicColor::Pink, SymbolicColor::Yellow);      // beacon 0, near
  s.drawBeacon(2500.0F, -500.0F, SymbolicColor::Pink, SymbolicColor::LightBlue);  // beacon 3, its diagonal
  s.run();
  ASSERT_EQ(s.result.landmarks.landmarks.size(), 1U);
  EXPECT_EQ(s.result.landmarks.landmarks[0].id, 0);
  Scene t;  // non-diagonal beacons are both kept
  t.drawBeacon(1200.0F, 250.0F, SymbolicColor::Pink, SymbolicColor::Yellow);
  t.drawBeacon(2500.0F, -500.0F, SymbolicColor::Yellow, SymbolicColor::Pink);
  t.run();
  EXPECT_EQ(t.result.landmarks.landmarks.size(), 2U);
}

void drawGoal(Scene& s, float d, SymbolicColor color) {
  const int x0 = static_cast<int>(104.0F - s.halfWidthPx(d, 400.0F));
  const int x1 = static_cast<int>(104.0F + s.halfWidthPx(d, 400.0F));
  s.image.rect(x0, static_cast<int>(s.rowAt(d, 300.0F)), x1, static_cast<int>(s.rowAt(d, 0.0F)), color);
}

TEST(Goal, GreenBelowAndNoneAboveIsAGoal) {
  Scene s;
  drawGoal(s, 2500.0F, SymbolicColor::Yellow);
  s.run();
  ASSERT_EQ(s.result.landmarks.landmarks.size(), 3U);  // the goal and its two posts
  const Landmark& l = s.result.landmarks.landmarks[0];
  EXPECT_EQ(l.type, LandmarkType::GoalCenter);
  EXPECT_EQ(l.id, 1);
  EXPECT_NEAR(l.distanceMm, 2500.0F, 0.1F * 2500.0F);
  EXPECT_NEAR(l.bearing, 0.0F, 0.03F);
}

// A goal as the camera sees it (data/fields: 800 wide, 300 high, 300 deep, 10 mm walls), its
// mouth at ground distance `d`, centred `y` to the left: every pixel whose ray meets a wall.
void drawGoalBoxes(Scene& s, float d, float y, SymbolicColor color) {
  struct Box {
    Eigen::Vector3f lo, hi;
  };
  const Box boxes[] = {{{d + 290.0F, y - 400.0F, 0.0F}, {d + 300.0F, y + 400.0F, 300.0F}},  // back
                       {{d, y + 400.0F, 0.0F}, {d + 300.0F, y + 410.0F, 300.0F}},           // left side
                       {{d, y - 410.0F, 0.0F}, {d + 300.0F, y - 400.0F, 300.0F}},           // right side
                       {{d, y - 400.0F, 290.0F}, {d + 300.0F, y + 400.0F, 300.0F}}};        // top
  const Eigen::Vector3f o = s.camera.position();
  for (int row = 0; row < s.image.height; ++row)
    for (int col = 0; col < s.image.width; ++col) {
      const Eigen::Vector3f r = s.camera.ray(static_cast<float>(col), static_cast<float>(row));
      for (const Box& b : boxes) {
        float t0 = 0.0F, t1 = 1e9F;
        for (int i = 0; i < 3; ++i) {
          if (std::abs(r[i]) < 1e-9F) {
            if (o[i] < b.lo[i] || o[i] > b.hi[i]) t0 = 2e9F;
            continue;
          }
          const float a = (b.lo[i] - o[i]) / r[i], c = (b.hi[i] - o[i]) / r[i];
          t0 = std::max(t0, std::min(a, c));
          t1 = std::min(t1, std::max(a, c));
        }
        if (t0 <= t1) {
          s.image.set(col, row, color);
          break;
        }
      }
    }
}

const Landmark* landmarkOf(const VisionResult& r, LandmarkType type) {
  for (const auto& l : r.landmarks.landmarks)
    if (l.type == type) return &l;
  return nullptr;
}

TEST(GoalPost, BothPostsOfAGoalAhead) {
  for (const float y : {0.0F, 300.0F, -500.0F}) {
    Scene s;
    drawGoalBoxes(s, 2000.0F, y, SymbolicColor::Yellow);
    s.run();
    const Landmark* left = landmarkOf(s.result, LandmarkType::GoalPostLeft);
    const Landmark* right = landmarkOf(s.result, LandmarkType::GoalPostRight);
    ASSERT_NE(left, nullptr) << y;
    ASSERT_NE(right, nullptr) << y;
    EXPECT_EQ(left->id, 1);
    EXPECT_EQ(right->id, 1);
    EXPECT_NEAR(left->bearing, std::atan2(y + 400.0F, 2000.0F), 0.02F) << y;
    EXPECT_NEAR(right->bearing, std::atan2(y - 400.0F, 2000.0F), 0.02F) << y;
    EXPECT_NEAR(left->distanceMm, std::hypot(2000.0F, y + 400.0F), 0.1F * 2000.0F) << y;
    EXPECT_NEAR(right->distanceMm, std::hypot(2000.0F, y - 400.0F), 0.1F * 2000.0F) << y;
    EXPECT_GT(left->distanceSigmaMm, 0.0F);
    EXPECT_GT(left->bearingSigma, 0.0F);
  }
}

TEST(GoalPost, SeenFromTheSideTheFrontPostIsTheLowestPoint) {
  // From off to the left of the goal its left side wall shows beyond the left post (its back
  // corner 9 px further left); the post is still the goal's nearest point, not the blob's end.
  Scene s;
  drawGoalBoxes(s, 1200.0F, -700.0F, SymbolicColor::LightBlue);
  s.run();
  const Landmark* left = landmarkOf(s.result, LandmarkType::GoalPostLeft);
  ASSERT_NE(left, nullptr);
  EXPECT_EQ(left->id, 0);
  EXPECT_NEAR(left->bearing, std::atan2(-300.0F, 1200.0F), 0.015F);
  EXPECT_NEAR(left->distanceMm, std::hypot(1200.0F, 300.0F), 0.08F * 1200.0F);
}

TEST(GoalPost, AtASlantTheVisiblePostIsFoundAndTheOtherNot) {
  // The goal off to the right and near: its right post is far out of view (-54 degrees).
  for (const float d : {750.0F, 900.0F}) {
    Scene s;
    drawGoalBoxes(s, d, -650.0F, SymbolicColor::Yellow);
    s.run();
    const Landmark* left = landmarkOf(s.result, LandmarkType::GoalPostLeft);
    ASSERT_NE(left, nullptr) << d;
    EXPECT_NEAR(left->bearing, std::atan2(-250.0F, d), 0.03F) << d;
    EXPECT_EQ(landmarkOf(s.result, LandmarkType::GoalPostRight), nullptr) << d;
  }
}

// The camera panned by `pan` (level, tilted 0.15 rad down), with a goal's mouth `d` ahead and
// centred `y` to the left: a robot beside the goal, looking along its side wall.
void drawPannedGoal(Scene& s, float d, float y, float pan) {
  s.camera = CameraModel{CameraIntrinsics{}, cameraPoseFromAngles(250.0F, 0.15F, pan)};
  s.image = TestImage{208, 160, SymbolicColor::None};
  s.carpet();
  drawGoalBoxes(s, d, y, SymbolicColor::Yellow);
  s.run();
}

TEST(GoalPost, FromOutsideASideWallTheNearPostIsNamedByThatWall) {
  // Beside the goal, outside its right wall (the robot of localisation seed 50): the near post
  // stands inside the blob, the wall's outer face running from it to the back corner (8 degrees
  // further right), the mouth on its other side. The far post is out of view. The centroid alone
  // would name the near post by the half it falls in, and take the corner for the other post.
  for (const float mirror : {1.0F, -1.0F})
    for (const float pan : {0.35F, 0.5F}) {
      Scene s;
      drawPannedGoal(s, 950.0F, mirror * 1252.0F, mirror * pan);
      const LandmarkType nearType = mirror > 0 ? LandmarkType::GoalPostRight : LandmarkType::GoalPostLeft;
      const LandmarkType farType = mirror > 0 ? LandmarkType::GoalPostLeft : LandmarkType::GoalPostRight;
      const Landmark* nearPost = landmarkOf(s.result, nearType);
      ASSERT_NE(nearPost, nullptr) << mirror << " " << pan;
      EXPECT_NEAR(nearPost->bearing, std::atan2(mirror * 852.0F, 950.0F), 0.015F) << mirror << " " << pan;
      EXPECT_NEAR(nearPost->distanceMm, std::hypot(950.0F, 852.0F), 0.05F * 1276.0F) << mirror << " " << pan;
      EXPECT_EQ(landmarkOf(s.result, farType), nullptr) << mirror << " " << pan;
    }
}

TEST(GoalPost, ABackCornerIsNotAPost) {
  // The same, panned so far that the near post is beyond the image edge: only the wall's outer
  // face shows, receding to the back corner, which no slant makes a far post.
  for (const float mirror : {1.0F, -1.0F}) {
    Scene s;
    drawPannedGoal(s, 950.0F, mirror * 1252.0F, mirror * 0.2F);
    ASSERT_NE(landmarkOf(s.result, LandmarkType::GoalCenter), nullptr) << mirror;
    EXPECT_EQ(landmarkOf(s.result, LandmarkType::GoalPostLeft), nullptr) << mirror;
    EXPECT_EQ(landmarkOf(s.result, LandmarkType::GoalPostRight), nullptr) << mirror;
  }
}

TEST(GoalPost, BothPostsFromOutsideASideWall) {
  // Outside the right wall with the whole goal in view: the near post with its outer face, and
  // the far post at the blob's end beyond the mouth, its foot below a ragged end column.
  for (const float mirror : {1.0F, -1.0F})
    for (const float y : {1252.0F, 900.0F, 600.0F}) {
      Scene s;
      drawPannedGoal(s, 950.0F, mirror * y, mirror * 0.65F);
      const Landmark* left = landmarkOf(s.result, LandmarkType::GoalPostLeft);
      const Landmark* right = landmarkOf(s.result, LandmarkType::GoalPostRight);
      ASSERT_NE(left, nullptr) << mirror << " " << y;
      ASSERT_NE(right, nullptr) << mirror << " " << y;
      const float leftY = mirror > 0 ? y + 400.0F : -y + 400.0F;
      const float rightY = mirror > 0 ? y - 400.0F : -y - 400.0F;
      EXPECT_NEAR(left->bearing, std::atan2(leftY, 950.0F), 0.02F) << mirror << " " << y;
      EXPECT_NEAR(right->bearing, std::atan2(rightY, 950.0F), 0.02F) << mirror << " " << y;
      EXPECT_NEAR(left->distanceMm, std::hypot(950.0F, leftY), 0.06F * std::hypot(950.0F, leftY)) << mirror << " " << y;
      EXPECT_NEAR(right->distanceMm, std::hypot(950.0F, rightY), 0.06F * std::hypot(950.0F, rightY))
          << mirror << " " << y;
    }
}

// A robot turned by `yaw`, its neck tilted down by `neckTilt` and its head panned by `pan` after
// it, so that the camera is rolled; a goal's mouth `d` ahead, centred `y` to the left.
void drawGoalFromRolledCamera(Scene& s, float d, float y, float yaw, float neckTilt, float pan) {
  const Eigen::Matrix3f r =
      (Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()) * Eigen::AngleAxisf(neckTilt, Eigen::Vector3f::UnitY()) *
       Eigen::AngleAxisf(pan, Eigen::Vector3f::UnitZ()))
          .toRotationMatrix();
  CameraPose pose = cameraPoseFromAngles(250.0F, 0.0F, 0.0F);
  for (int row = 0; row < 3; ++row)
    for (int c = 0; c < 3; ++c) pose.rotation[static_cast<std::size_t>(row * 3 + c)] = r(row, c);
  s.camera = CameraModel{CameraIntrinsics{}, pose};
  s.image = TestImage{208, 160, SymbolicColor::None};
  for (int row = 0; row < s.image.height; ++row)
    for (int col = 0; col < s.image.width; ++col) {
      Vec2 ground;
      if (s.camera.intersectPlane(static_cast<float>(col), static_cast<float>(row), 0.0F, ground))
        s.image.set(col, row, SymbolicColor::Green);
    }
  drawGoalBoxes(s, d, y, SymbolicColor::Yellow);
  s.run();
}

TEST(GoalPost, UnderRollThePostAtTheBlobsEndIsFoundAndTheCutEndIsNot) {
  // Localisation seed 8: the robot outside the goal's left wall, head panned far right with the
  // neck tilted, the left post beyond the image's left border. Rolled, that border cuts the goal's
  // outline over several columns, and the right post's edge leans; the outline is taken in the
  // image turned by the roll (an image-row outline with the step rule lost this post).
  for (const float pan : {-1.05F, -1.25F, -1.35F}) {
    Scene s;
    drawGoalFromRolledCamera(s, 1642.0F, -540.0F, 0.38F, 0.4F, pan);
    const Landmark* right = landmarkOf(s.result, LandmarkType::GoalPostRight);
    ASSERT_NE(right, nullptr) << pan;
    EXPECT_NEAR(right->bearing, std::atan2(-940.0F, 1642.0F), 0.015F) << pan;
    EXPECT_NEAR(right->distanceMm, std::hypot(1642.0F, 940.0F), 0.05F * 1892.0F) << pan;
    EXPECT_EQ(landmarkOf(s.result, LandmarkType::GoalPostLeft), nullptr) << pan;
  }
}

TEST(GoalPost, UnderRollNoPostIsReportedElsewhere) {
  // Goals ahead, the head panned across them with the neck tilted 0.5 rad (the body turned so that
  // the camera looks about at the goal): every post reported is within 3 degrees of a true post of
  // its name, and most views report one. Read in unturned image rows, these 225 views give posts
  // off by more than that (the back wall's nearest point, or the outline's end where the image
  // border cuts it; docs/results/goal-posts.md).
  int views = 0;
  int withPost = 0;
  for (const float d : {1800.0F, 2400.0F, 3000.0F})
    for (const float y : {-300.0F, 0.0F, 300.0F})
      for (int k = -12; k <= 12; ++k) {
        const float pan = 0.1F * static_cast<float>(k);
        Scene s;
        drawGoalFromRolledCamera(s, d, y, -pan, 0.5F, pan);
        bool any = false;
        for (const Landmark& l : s.result.landmarks.landmarks) {
          if (l.type == LandmarkType::GoalCenter) continue;
          const float truth = std::atan2(y + (l.type == LandmarkType::GoalPostLeft ? 400.0F : -400.0F), d);
          EXPECT_NEAR(l.bearing, truth, 0.05F) << d << " " << y << " " << pan;
          any = true;
        }
        ++views;
        withPost += any ? 1 : 0;
      }
  EXPECT_GE(withPost, views * 8 / 10);
}

TEST(GoalPost, APostBeyondTheImageEdgeIsNotReported) {
  Scene s;
  drawGoalBoxes(s, 1000.0F, 500.0F, SymbolicColor::Yellow);  // the left post is out of view
  s.run();
  ASSERT_NE(landmarkOf(s.result, LandmarkType::GoalCenter), nullptr);
  EXPECT_EQ(landmarkOf(s.result, LandmarkType::GoalPostLeft), nullptr);
  const Landmark* right = landmarkOf(s.result, LandmarkType::GoalPostRight);
  ASSERT_NE(right, nullptr);
  EXPECT_NEAR(right->bearing, std::atan2(100.0F, 1000.0F), 0.02F);
}

TEST(GoalPost, NoGreenBelowThePostIsNotReported) {
  Scene s;
  drawGoalBoxes(s, 2000.0F, 0.0F, SymbolicColor::Yellow);
  float px = 0.0F, py = 0.0F;
  ASSERT_TRUE(s.camera.project(Eigen::Vector3f(2000.0F, -400.0F, 0.0F), px, py));
  // Something not green under the right post (a robot's white leg, say).
  s.image.rect(static_cast<int>(px) - 3, static_cast<int>(py) + 1, static_cast<int>(px) + 3, 159, SymbolicColor::White);
  s.run();
  EXPECT_NE(landmarkOf(s.result, LandmarkType::GoalPostLeft), nullptr);
  EXPECT_EQ(landmarkOf(s.result, LandmarkType::GoalPostRight), nullptr);
}

TEST(Goal, GreenAboveIsRefused) {
  Scene s;
  drawGoal(s, 2500.0F, SymbolicColor::LightBlue);
  s.image.rect(0, 0, 207, 60, SymbolicColor::Green);
  s.run();
  EXPECT_TRUE(s.result.landmarks.landmarks.empty());
}

TEST(Goal, NoGreenBelowIsRefused) {
  Scene s;
  drawGoal(s, 2500.0F, SymbolicColor::LightBlue);
  s.image.rect(0, static_cast<int>(s.rowAt(2500.0F, 0.0F)) + 1, 207, 159, SymbolicColor::None);
  s.run();
  EXPECT_TRUE(s.result.landmarks.landmarks.empty());
}

TEST(Player, UniformWithWhiteOnBothSides) {
  Scene s;
  s.image.rect(60, 70, 100, 95, SymbolicColor::White);
  s.image.rect(75, 75, 85, 85, SymbolicColor::Red);
  s.image.rect(130, 70, 170, 95, SymbolicColor::White);
  s.image.rect(145, 75, 155, 85, SymbolicColor::DarkBlue);
  s.run();
  ASSERT_EQ(s.result.players.players.size(), 2U);
  EXPECT_TRUE(s.result.players.players[0].redTeam);
  EXPECT_FALSE(s.result.players.players[1].redTeam);
  EXPECT_GT(s.result.players.players[0].bearing, 0.0F);  // left of centre
  EXPECT_LT(s.result.players.players[1].bearing, 0.0F);
}

TEST(Player, WhiteOnOneSideOnlyIsRefused) {
  Scene s;
  s.image.rect(60, 70, 80, 95, SymbolicColor::White);
  s.image.rect(75, 75, 85, 85, SymbolicColor::Red);
  s.run();
  EXPECT_TRUE(s.result.players.players.empty());
}

TEST(Player, TooSmallIsRefused) {
  Scene s;
  s.image.rect(60, 70, 100, 95, SymbolicColor::White);
  s.image.rect(80, 80, 80, 80, SymbolicColor::Red);  // one pixel: edge and area too small
  s.run();
  EXPECT_TRUE(s.result.players.players.empty());
}

TEST(LinePoints, WhiteLineOnTheCarpetIsFoundOnTheGround) {
  Scene s;
  const int r0 = static_cast<int>(s.rowAt(1012.5F, 0.0F));
  const int r1 = static_cast<int>(s.rowAt(987.5F, 0.0F));
  s.image.rect(0, r0, 207, std::max(r0, r1), SymbolicColor::White);
  s.run();
  ASSERT_GE(s.result.linePoints.points.size(), 10U);
  for (const Vec2& p : s.result.linePoints.points) EXPECT_NEAR(p.x, 1000.0F, 80.0F);
}

TEST(Horizon, LevelCameraHasItInTheMiddleAndTiltMovesItUp) {
  CameraModel level(CameraIntrinsics{}, cameraPoseFromAngles(250.0F, 0.0F, 0.0F));
  EXPECT_NEAR(level.horizonRow(104.0F), 79.5F, 0.01F);
  CameraModel down(CameraIntrinsics{}, cameraPoseFromAngles(250.0F, 10.0F * kPi / 180.0F, 0.0F));
  EXPECT_LT(down.horizonRow(104.0F), 79.5F - 30.0F);
  // Sky skipping: nothing to skip for a level camera; looking up 30 degrees, the rows more than
  // 25 degrees above level (down to about row 96) are sky, and the horizon is lower still.
  RecognitionParameters p;
  EXPECT_EQ(skyLineRow(level, p), 0);
  CameraModel up(CameraIntrinsics{}, cameraPoseFromAngles(250.0F, -30.0F * kPi / 180.0F, 0.0F));
  EXPECT_NEAR(up.elevationRow(103.5F, 25.0F * kPi / 180.0F),
              79.5F + CameraIntrinsics{}.fy() * std::tan(5.0F * kPi / 180.0F), 0.05F);
  // The corners' rays are lower at the same row, so the sky line (taken over both ends) is higher.
  EXPECT_GT(skyLineRow(up, p), 60);
  EXPECT_LE(static_cast<float>(skyLineRow(up, p)), up.elevationRow(103.5F, 25.0F * kPi / 180.0F));
  EXPECT_LT(static_cast<float>(skyLineRow(up, p)), up.horizonRow(104.0F));
}

TEST(CameraModel, ProjectAndRayAgree) {
  CameraModel camera(CameraIntrinsics{}, cameraPoseFromAngles(220.0F, 0.3F, -0.4F));
  const Eigen::Vector3f point(900.0F, -300.0F, 40.0F);
  float px = 0.0F, py = 0.0F;
  ASSERT_TRUE(camera.project(point, px, py));
  const Eigen::Vector3f direction = (point - camera.position()).normalized();
  EXPECT_NEAR(camera.ray(px, py).dot(direction), 1.0F, 1e-5F);
  Vec2 ground;
  ASSERT_TRUE(camera.intersectPlane(px, py, 40.0F, ground));
  EXPECT_NEAR(ground.x, 900.0F, 0.5F);
  EXPECT_NEAR(ground.y, -300.0F, 0.5F);
  EXPECT_FALSE(camera.project(Eigen::Vector3f(-500.0F, 0.0F, 0.0F), px, py));
}

}  // namespace
}  // namespace trot::vision
