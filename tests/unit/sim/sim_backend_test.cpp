// The sim backend over the HAL: frames and sensors arrive in lockstep, and each failure switch
// shows in what the firmware would read.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include <cmath>

#include <Eigen/Geometry>

#include "trot/motion/kinematics.hpp"
#include "trot/motion/walk_engine.hpp"
#include "trot/sim/sim_backend.hpp"

using namespace trot;
using namespace trot::sim;

namespace {
hal::BackendOptions lockstep() {
  hal::BackendOptions o;
  o.lockstep = true;
  o.seed = 5;
  return o;
}
std::vector<std::uint8_t> nextFrame(SimBackend& b, hal::CameraFrame& frame) {
  for (int i = 0; i < 8; ++i) b.advance();
  EXPECT_TRUE(b.camera().waitFrame(frame, 0));
  return {frame.yuyv, frame.yuyv + frame.bytes()};
}
}  // namespace

TEST(SimBackend, DeliversJointFramesAndCameraFramesInLockstep) {
  SimBackend b(lockstep(), loadField(defaultFieldPath()));
  hal::JointSensorFrame joints;
  EXPECT_FALSE(b.jointSensors().waitFrame(joints, 0));
  b.advance();
  ASSERT_TRUE(b.jointSensors().waitFrame(joints, 0));
  EXPECT_EQ(joints.timestamp, 5 * hal::kNsPerMs);
  hal::CameraFrame frame;
  const auto pixels = nextFrame(b, frame);
  EXPECT_EQ(frame.width, 208);
  EXPECT_EQ(frame.height, 160);
  EXPECT_EQ(b.framesRendered(), 1U);
  // Looking straight ahead from (-800, 0) the camera sees carpet.
  const auto& labels = b.lastLabels();
  EXPECT_GT(std::count(labels.begin(), labels.begin() + 208 * 160, static_cast<std::uint8_t>(SymbolicColor::Green)), 3000);
  EXPECT_NEAR(b.imu().read().acceleration[2], 9.81, 0.5);
}

TEST(SimBackend, FailureSwitchesShowInTheSensors) {
  SimBackend b(lockstep(), loadField(defaultFieldPath()));
  hal::CameraFrame frame;
  const auto normal = nextFrame(b, frame);
  Failures f;
  f.camera = Failures::Camera::Off;
  b.setFailures(f);
  const auto off = nextFrame(b, frame);
  EXPECT_TRUE(std::all_of(off.begin(), off.end(), [](std::uint8_t v) { return v == 0; }));
  f.camera = Failures::Camera::Stuck;
  b.setFailures(f);
  EXPECT_EQ(nextFrame(b, frame), normal);  // the last good image, again
  f.camera = Failures::Camera::Ok;
  f.stuckJoint = static_cast<int>(hal::Joint::HeadPan);
  f.fallen = true;
  b.setFailures(f);
  hal::JointTargets t;
  t.angles[static_cast<std::size_t>(hal::Joint::HeadPan)] = 1.0F;
  t.angles[static_cast<std::size_t>(hal::Joint::HeadTilt)] = -0.5F;
  t.stiffness.fill(1.0F);
  b.jointActuators().write(t);
  for (int i = 0; i < 100; ++i) b.advance();
  hal::JointSensorFrame joints;
  ASSERT_TRUE(b.jointSensors().waitFrame(joints, 0));
  EXPECT_NEAR(joints.angles[static_cast<std::size_t>(hal::Joint::HeadPan)], 0.0, 0.02);
  EXPECT_NEAR(joints.angles[static_cast<std::size_t>(hal::Joint::HeadTilt)], -0.5, 0.02);
  EXPECT_NEAR(b.imu().read().acceleration[1], 9.81, 0.5);
}

// What vision needs: the camera pose the firmware computes from the backend's sensors (joint
// angles, the accelerometer's tilt; CameraPoseProvider's math) is the one the world renders
// from, standing in the walk's stance (nose 2.4 degrees down: the hind legs are longer).
TEST(SimBackend, SensorsGiveTheCameraPoseTheWorldRendersFrom) {
  SimBackend b(lockstep(), loadField(defaultFieldPath()));
  const motion::RobotModel& model = b.world().robotModel();
  const motion::WalkEngine walk(model, motion::WalkParameters{});
  hal::JointTargets t;
  std::copy(walk.standPose().begin(), walk.standPose().end(), t.angles.begin());
  t.angles[0] = -0.3F;  // head tilted down, panned a little
  t.angles[1] = 0.4F;
  t.stiffness.fill(1.0F);
  b.jointActuators().write(t);
  for (int i = 0; i < 200; ++i) b.advance();
  hal::JointSensorFrame joints;
  ASSERT_TRUE(b.jointSensors().waitFrame(joints, 0));
  motion::JointArray angles{};
  std::copy(joints.angles.begin(), joints.angles.end(), angles.begin());
  motion::BodyPose body = motion::bodyPoseFromFeet(model, angles);
  double pitch = 0.0, roll = 0.0;
  ASSERT_TRUE(motion::tiltFromAccelerometer(b.imu().read().acceleration, pitch, roll));
  EXPECT_GT(b.world().robot(0).bodyPitch, 0.03);
  EXPECT_NEAR(pitch, b.world().robot(0).bodyPitch, 0.01);
  EXPECT_NEAR(roll, 0.0, 0.01);
  body.pitch = pitch;
  body.roll = roll;
  const Eigen::Isometry3d firmware = motion::cameraInGround(model, angles, body);
  const CameraView truth = b.world().camera(0);
  const SimRobot& r = b.world().robot(0);
  // The world's camera in the robot's ground frame.
  const Eigen::Vector3d p(truth.position[0] - r.x, truth.position[1] - r.y, truth.position[2]);
  const Eigen::Vector3d local = Eigen::AngleAxisd(-r.theta, Eigen::Vector3d::UnitZ()) * p;
  EXPECT_NEAR((firmware.translation() - local).norm(), 0.0, 2.0);
  Eigen::Matrix3d rotation;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rotation(i, j) = truth.rotation[static_cast<std::size_t>(3 * i + j)];
  const Eigen::Vector3d axis = Eigen::AngleAxisd(-r.theta, Eigen::Vector3d::UnitZ()) * rotation.col(0);
  EXPECT_LT(std::acos(std::clamp(axis.dot(firmware.linear().col(0)), -1.0, 1.0)), 0.015);  // IMU and encoder noise
}

// Walking too: the camera's height comes from the carpet under the stance feet (the plane
// through all four feet floated half a lift up: 4.5 mm low on average, 9 mm at worst).
TEST(SimBackend, WalkingTheSensorsGiveTheCameraPoseTheWorldRendersFrom) {
  SimBackend b(lockstep(), loadField(defaultFieldPath()));
  const motion::RobotModel& model = b.world().robotModel();
  motion::WalkEngine walk(model, motion::WalkParameters{});
  hal::JointTargets t;
  motion::JointArray a = walk.standPose();
  t.stiffness.fill(1.0F);
  double sumDz = 0, maxDz = 0, sumAx = 0, maxAx = 0; int n = 0;
  for (int i = 0; i < 1200; ++i) {
    walk.step({200.0F, 0.0F, 0.3F}, 0.005F, a);
    a[0] = -0.3F; a[1] = 0.4F;
    std::copy(a.begin(), a.end(), t.angles.begin());
    b.jointActuators().write(t);
    b.advance();
    if (i < 400) continue;
    hal::JointSensorFrame joints;
    b.jointSensors().waitFrame(joints, 0);
    motion::JointArray angles{};
    std::copy(joints.angles.begin(), joints.angles.end(), angles.begin());
    motion::BodyPose body = motion::bodyPoseFromFeet(model, angles);
    double pitch = 0.0, roll = 0.0;
    motion::tiltFromAccelerometer(b.imu().read().acceleration, pitch, roll);
    body.pitch = pitch; body.roll = roll;
    const Eigen::Isometry3d firmware = motion::cameraInGround(model, angles, body);
    const CameraView truth = b.world().camera(0);
    const SimRobot& r = b.world().robot(0);
    const double dz = firmware.translation().z() - truth.position[2];
    Eigen::Matrix3d rotation;
    for (int i2 = 0; i2 < 3; ++i2) for (int j = 0; j < 3; ++j) rotation(i2, j) = truth.rotation[static_cast<std::size_t>(3 * i2 + j)];
    const Eigen::Vector3d axis = Eigen::AngleAxisd(-r.theta, Eigen::Vector3d::UnitZ()) * rotation.col(0);
    const double ax = std::acos(std::clamp(axis.dot(firmware.linear().col(0)), -1.0, 1.0));
    sumDz += dz; maxDz = std::max(maxDz, std::abs(dz)); sumAx += ax; maxAx = std::max(maxAx, ax); ++n;
  }
  EXPECT_NEAR(sumDz / n, 0.0, 1.0);
  EXPECT_LT(maxDz, 6.0);
  EXPECT_LT(sumAx / n, 0.01);  // IMU and encoder noise
  EXPECT_LT(maxAx, 0.04);
}
