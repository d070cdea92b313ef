#include <gtest/gtest.h>

#include <cmath>

#include "trot/motion/walk_engine.hpp"

namespace trot::motion {
namespace {

const RobotModel& model() {
  static const RobotModel m = loadRobotModel(defaultRobotModelPath());
  return m;
}

constexpr float kDt = 0.005F;

float largestChange(const JointArray& a, const JointArray& b) {
  float m = 0.0F;
  for (std::size_t j = 3; j < hal::kJointCount; ++j) m = std::max(m, std::abs(a[j] - b[j]));
  return m;
}

TEST(Walk, StandPoseIsTheStanceThroughIk) {
  const WalkEngine walk(model(), WalkParameters{});
  EXPECT_TRUE(model().withinLimits(walk.standPose()));
  const Eigen::Vector3d foot = footPosition(model(), Leg::LF, walk.standPose());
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
        WalkEngine walk(model(), p);
        JointArray angles = walk.standPose();
        JointArray previous = angles;
        for (int i = 0; i < 600; ++i) {
          // Walk for 2 s, then ask to stop.
          const Pose2 request = i < 400 ? Pose2{vx, vy, w} : Pose2{};
          walk.step(request, kDt, angles);
          ASSERT_TRUE(model().withinLimits(angles)) << vx << " " << vy << " " << w << " step " << i;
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
  WalkEngine walk(model(), WalkParameters{});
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
  WalkEngine walk(model(), WalkParameters{});
  JointArray angles = walk.standPose();
  for (int i = 0; i < 400; ++i) walk.step({200, 0, 0}, kDt, angles);  // 2 s
  EXPECT_NEAR(walk.velocity().x, 200.0F, 1e-3);
  // Fade-in (0.15 s) and acceleration (200 / 900 s) cost about 0.26 s of distance.
  EXPECT_GT(walk.odometry().x, 330.0F);
  EXPECT_LT(walk.odometry().x, 400.0F);
  EXPECT_NEAR(walk.odometry().y, 0.0F, 1e-3);
  WalkEngine turn(model(), WalkParameters{});
  for (int i = 0; i < 400; ++i) turn.step({0, 0, 1.0F}, kDt, angles);
  EXPECT_GT(turn.odometry().theta, 1.5F);
  EXPECT_LT(turn.odometry().theta, 2.0F);
}

TEST(Walk, FeetLiftInPairs) {
  WalkEngine walk(model(), WalkParameters{});
  JointArray angles = walk.standPose();
  double lfMax = -1e9;
  for (int i = 0; i < 400; ++i) {
    walk.step({150, 0, 0}, kDt, angles);
    const auto feet = footPositions(model(), angles);
    // Diagonal partners share their height; the other pair is on the ground while one swings.
    EXPECT_NEAR(feet[legIndex(Leg::LF)].z() + 105.0, feet[legIndex(Leg::RH)].z() + 113.0, 1e-2);
    lfMax = std::max(lfMax, feet[legIndex(Leg::LF)].z());
  }
  EXPECT_NEAR(lfMax, -105.0 + WalkParameters{}.stepHeightMm, 0.5);
}

}  // namespace
}  // namespace trot::motion
