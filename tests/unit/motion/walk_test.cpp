#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "motion_fixture.hpp"
#include "trot/motion/leg_odometry.hpp"
#include "trot/motion/walk_engine.hpp"

namespace trot::motion {
namespace {
using trot::testing::robotModel;

constexpr float kDt = 0.005F;

float largestChange(const JointArray& a, const JointArray& b) {
  float m = 0.0F;
  for (std::size_t j = 3; j < hal::kJointCount; ++j) m = std::max(m, std::abs(a[j] - b[j]));
  return m;
}

TEST(Walk, StandPoseIsTheStanceThroughIk) {
  const WalkEngine walk(robotModel(), WalkParameters{});
  EXPECT_TRUE(robotModel().withinLimits(walk.standPose()));
  const Eigen::Vector3d foot = footPosition(robotModel(), Leg::LF, walk.standPose());
  EXPECT_NEAR(foot.z(), -105.0, 1e-3);
}

TEST(Walk, StaysWithinLimitsAndMovesSmoothlyOverAGridOfRequests) {
  const WalkParameters p;
  // The servo limit (7 rad/s) is 0.035 rad per 5 ms step.
  const float servoStep = 7.0F * kDt;
  int cases = 0;
  for (float vx : {-300.0F, -150.0F, 0.0F, 150.0F, 300.0F, 600.0F})
    for (float vy : {-180.0F, 0.0F, 180.0F})
      for (float w : {-1.6F, 0.0F, 1.6F}) {
        WalkEngine walk(robotModel(), p);
        JointArray angles = walk.standPose();
        JointArray previous = angles;
        for (int i = 0; i < 600; ++i) {
          // Walk for 2 s, then ask to stop.
          const Pose2 request = i < 400 ? Pose2{vx, vy, w} : Pose2{};
          walk.step(request, kDt, angles);
          ASSERT_TRUE(robotModel().withinLimits(angles)) << vx << " " << vy << " " << w << " step " << i;
          ASSERT_LT(largestChange(angles, previous), servoStep) << vx << " " << vy << " " << w << " step " << i;
          previous = angles;
        }
        EXPECT_EQ(walk.ikFailures(), 0);
        EXPECT_EQ(walk.clippedSteps(), 0) << vx << " " << vy << " " << w;
        EXPECT_TRUE(walk.standing()) << vx << " " << vy << " " << w;
        EXPECT_LT(largestChange(angles, walk.standPose()), 1e-5F);
        ++cases;
      }
  EXPECT_EQ(cases, 54);
}

TEST(Walk, SuddenRequestChangesDoNotJump) {
  WalkEngine walk(robotModel(), WalkParameters{});
  JointArray angles = walk.standPose();
  JointArray previous = angles;
  const Pose2 requests[] = {{300, 0, 0}, {-300, 180, 1.6F}, {0, -180, -1.6F}, {300, 180, 0}};
  for (int i = 0; i < 1200; ++i) {
    walk.step(requests[(i / 100) % 4], kDt, angles);
    ASSERT_LT(largestChange(angles, previous), 7.0F * kDt) << i;
    previous = angles;
  }
}

TEST(Walk, OdometryFollowsTheExecutedVelocity) {
  WalkEngine walk(robotModel(), WalkParameters{});
  JointArray angles = walk.standPose();
  for (int i = 0; i < 400; ++i) walk.step({200, 0, 0}, kDt, angles);  // 2 s
  EXPECT_NEAR(walk.velocity().x, 200.0F, 1e-3);
  // Fade-in (0.15 s) and acceleration (200 / 900 s) cost about 0.26 s of distance.
  EXPECT_GT(walk.odometry().x, 330.0F);
  EXPECT_LT(walk.odometry().x, 400.0F);
  EXPECT_NEAR(walk.odometry().y, 0.0F, 1e-3);
  WalkEngine turn(robotModel(), WalkParameters{});
  for (int i = 0; i < 400; ++i) turn.step({0, 0, 1.0F}, kDt, angles);
  EXPECT_GT(turn.odometry().theta, 1.5F);
  EXPECT_LT(turn.odometry().theta, 2.0F);
}

TEST(Walk, FeetLiftInPairs) {
  WalkEngine walk(robotModel(), WalkParameters{});
  JointArray angles = walk.standPose();
  double lfMax = -1e9;
  for (int i = 0; i < 400; ++i) {
    walk.step({150, 0, 0}, kDt, angles);
    const auto feet = footPositions(robotModel(), angles);
    // Diagonal partners share their height; the other pair is on the ground while one swings.
    EXPECT_NEAR(feet[legIndex(Leg::LF)].z() + 105.0, feet[legIndex(Leg::RH)].z() + 113.0, 1e-2);
    lfMax = std::max(lfMax, feet[legIndex(Leg::LF)].z());
  }
  EXPECT_NEAR(lfMax, -105.0 + WalkParameters{}.stepHeightMm, 0.5);
}

// Leg odometry on the walk's own joint angles (no servo lag, no slip) is close to the walk's
// odometry: the stance feet are told from the swing feet at any stride, and their motion is the
// body's. It is a little less (3-9 %): for a few steps around each touchdown all four feet are
// within the stance tolerance, and the two that are just lifting or landing hold the body back.
TEST(LegOdometry, OnTheWalksAnglesIsTheWalksOdometry) {
  for (const Pose2& request : {Pose2{150, 0, 0}, Pose2{250, 0, 0}, Pose2{-200, 0, 0}, Pose2{0, 150, 0},
                               Pose2{0, 0, 1.2F}, Pose2{120, -80, 0.6F}}) {
    WalkEngine walk(robotModel(), WalkParameters{});
    LegOdometry legs(robotModel());
    JointArray angles = walk.standPose();
    legs.update(angles);
    for (int i = 0; i < 500; ++i) {
      walk.step(request, kDt, angles);
      legs.update(angles);
    }
    const Pose2& w = walk.odometry();
    const Pose2& l = legs.odometry();
    const float scale = std::hypot(w.x, w.y);
    EXPECT_NEAR(l.x, w.x, 3.0F + 0.1F * scale) << request.x << " " << request.y << " " << request.theta;
    EXPECT_NEAR(l.y, w.y, 3.0F + 0.1F * scale) << request.x << " " << request.y << " " << request.theta;
    EXPECT_NEAR(std::remainder(l.theta - w.theta, 6.2831853F), 0.0F, 0.02F + 0.1F * std::abs(request.theta) * 2.5F)
        << request.x << " " << request.y << " " << request.theta;
  }
}

TEST(LegOdometry, StandingStillAndBadAnglesMoveNothing) {
  const WalkEngine walk(robotModel(), WalkParameters{});
  LegOdometry legs(robotModel());
  for (int i = 0; i < 100; ++i) legs.update(walk.standPose());
  JointArray bad = walk.standPose();
  bad[4] = std::numeric_limits<float>::quiet_NaN();
  legs.update(bad);
  legs.update(walk.standPose());
  EXPECT_NEAR(legs.odometry().x, 0.0F, 1e-3);
  EXPECT_NEAR(legs.odometry().y, 0.0F, 1e-3);
  EXPECT_NEAR(legs.odometry().theta, 0.0F, 1e-5);
}

}  // namespace
}  // namespace trot::motion
