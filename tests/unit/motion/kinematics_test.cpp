#include "trot/motion/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "motion_fixture.hpp"
#include "trot/util/rng.hpp"

namespace trot::motion {
namespace {
using trot::testing::robotModel;

double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * rng.uniform(); }

TEST(Kinematics, ModelHasTheErs7Camera) {
  EXPECT_EQ(robotModel().camera.width, 208);
  EXPECT_EQ(robotModel().camera.height, 160);
  EXPECT_NEAR(robotModel().camera.fovX * 180 / std::numbers::pi, 56.9, 1e-9);
  EXPECT_EQ(robotModel().psd.size(), 2U);
}

TEST(Kinematics, StraightLegHangsBelowTheShoulder) {
  const Eigen::Vector3d foot = footPosition(robotModel(), Leg::LF, LegAngles{});
  EXPECT_NEAR(foot.x(), 65, 1e-9);
  EXPECT_NEAR(foot.y(), 62.5, 1e-9);
  EXPECT_NEAR(foot.z(), -141, 1e-9);
  // Positive rotator swings the leg forward; positive abductor spreads it outwards.
  EXPECT_GT(footPosition(robotModel(), Leg::LF, LegAngles{0.3, 0, 0}).x(), 65);
  EXPECT_GT(footPosition(robotModel(), Leg::LF, LegAngles{0, 0.3, 0}).y(), 62.5);
  EXPECT_LT(footPosition(robotModel(), Leg::RF, LegAngles{0, 0.3, 0}).y(), -62.5);
  // Front elbows bend the foot forward, hind knees backward.
  EXPECT_GT(footPosition(robotModel(), Leg::LF, LegAngles{0, 0, 0.5}).x(), 65);
  EXPECT_LT(footPosition(robotModel(), Leg::LH, LegAngles{0, 0, 0.5}).x(), -65);
}

TEST(Kinematics, IkInvertsFkOnRandomReachablePoses) {
  Rng rng = Rng::stream(1234, 6);
  int tested = 0;
  for (int i = 0; i < 4000; ++i) {
    const Leg leg = kLegs[static_cast<std::size_t>(i) % 4];
    const LegSpec& spec = robotModel().leg(leg);
    LegAngles a{uniform(rng, spec.joints[0].min, spec.joints[0].max),
                uniform(rng, spec.joints[1].min, std::min(spec.joints[1].max, 1.4)),
                uniform(rng, 0.05, spec.joints[2].max)};
    const Eigen::Vector3d foot = footPosition(robotModel(), leg, a);
    const IkResult r = legIk(robotModel(), leg, foot);
    ASSERT_TRUE(r.ok()) << describe(robotModel(), leg, foot, r);
    EXPECT_LT((footPosition(robotModel(), leg, r.angles) - foot).norm(), 1e-6);
    EXPECT_NEAR(r.angles.knee, a.knee, 1e-6);
    ++tested;
  }
  EXPECT_EQ(tested, 4000);
}

TEST(Kinematics, UnreachableTargetsGiveAClearStatus) {
  const Eigen::Vector3d far(65, 62.5, -300);
  const IkResult r = legIk(robotModel(), Leg::LF, far);
  EXPECT_EQ(r.status, IkStatus::TooFar);
  EXPECT_NE(describe(robotModel(), Leg::LF, far, r).find("out of reach"), std::string::npos);
  // Straight up into the body needs a rotator beyond its range.
  const IkResult up = legIk(robotModel(), Leg::LF, Eigen::Vector3d(65, 62.5, 130));
  EXPECT_FALSE(up.ok());
  EXPECT_EQ(legIk(robotModel(), Leg::LF, Eigen::Vector3d(65, 62.5, -0.5)).status, IkStatus::TooClose);
}

TEST(Kinematics, CameraLooksForwardFromAboveTheNeck) {
  JointArray angles{};
  const Eigen::Isometry3d cam = cameraInBody(robotModel(), angles);
  EXPECT_NEAR(cam.translation().x(), 67.5 + 81.0, 1e-9);
  EXPECT_NEAR(cam.translation().z(), 19.5 + 80 - 14.6, 1e-9);
  EXPECT_NEAR(cam.linear()(0, 0), 1.0, 1e-12);
  angles[static_cast<std::size_t>(hal::Joint::HeadTilt)] = -0.5;  // negative tilt looks down
  EXPECT_LT((cameraInBody(robotModel(), angles).linear() * Eigen::Vector3d::UnitX()).z(), -0.3);
}

TEST(Kinematics, BodyPoseFromLevelFeet) {
  JointArray angles{};
  for (Leg leg : kLegs) {
    const Eigen::Vector3d foot = robotModel().leg(leg).shoulder + Eigen::Vector3d(0, 0, -110);
    const IkResult r = legIk(robotModel(), leg, foot);
    ASSERT_TRUE(r.ok());
    setLegAngles(leg, r.angles, angles);
  }
  const BodyPose pose = bodyPoseFromFeet(robotModel(), angles);
  // Joint angles are floats: a few micrometres and microradians of rounding.
  EXPECT_NEAR(pose.height, 110, 1e-3);
  EXPECT_NEAR(pose.pitch, 0, 1e-5);
  EXPECT_NEAR(pose.roll, 0, 1e-5);
  // Hind legs longer than the front ones: the nose goes down (positive pitch).
  for (Leg leg : {Leg::LH, Leg::RH}) {
    const IkResult r = legIk(robotModel(), leg, robotModel().leg(leg).shoulder + Eigen::Vector3d(0, 0, -130));
    setLegAngles(leg, r.angles, angles);
  }
  const BodyPose tilted = bodyPoseFromFeet(robotModel(), angles);
  EXPECT_NEAR(tilted.pitch, std::atan2(20.0, 130.0), 1e-5);
  // The camera in the ground frame reflects the body's tilt.
  const Eigen::Isometry3d cam = cameraInGround(robotModel(), JointArray{}, pose);
  EXPECT_NEAR(cam.translation().z(), 110 + 19.5 + 80 - 14.6, 1e-3);
}

TEST(Kinematics, AccelerometerTilt) {
  double pitch = 0;
  double roll = 0;
  ASSERT_TRUE(tiltFromAccelerometer({0.0F, 0.0F, 9.81F}, pitch, roll));
  EXPECT_NEAR(pitch, 0, 1e-6);
  // Nose down: gravity's up direction leans backwards in the body frame.
  ASSERT_TRUE(tiltFromAccelerometer({-9.81F * std::sin(0.2F), 0.0F, 9.81F * std::cos(0.2F)}, pitch, roll));
  EXPECT_NEAR(pitch, 0.2, 1e-5);
  EXPECT_FALSE(tiltFromAccelerometer({0.0F, 0.0F, 0.0F}, pitch, roll));
}

TEST(Kinematics, LookAtPutsThePointOnTheOpticalAxis) {
  const BodyPose pose{0.05, 0.0, 105.0};
  for (const Eigen::Vector3d& target : {Eigen::Vector3d(1000, 300, 40), Eigen::Vector3d(400, -200, 40),
                                       Eigen::Vector3d(600, 0, 40)}) {
    const HeadAngles h = lookAt(robotModel(), target, pose, 0.0);
    JointArray angles{};
    angles[0] = static_cast<float>(h.tilt);
    angles[1] = static_cast<float>(h.pan);
    angles[2] = static_cast<float>(h.nod);
    const Eigen::Isometry3d cam = cameraInGround(robotModel(), angles, pose);
    const Eigen::Vector3d direction = (target - cam.translation()).normalized();
    const Eigen::Vector3d axis = cam.linear() * Eigen::Vector3d::UnitX();
    EXPECT_GT(direction.dot(axis), std::cos(0.02)) << target.transpose();
  }
}

TEST(Kinematics, CentreOfMassLiesInsideTheBody) {
  const Eigen::Vector3d com = centreOfMass(robotModel(), JointArray{});
  EXPECT_LT(std::abs(com.x()), 60);
  EXPECT_NEAR(com.y(), 0, 1e-9);
}

}  // namespace
}  // namespace trot::motion
