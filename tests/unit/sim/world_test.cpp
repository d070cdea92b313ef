// Physics glue: legs move the body, still legs do not, the ball rolls, slows, rebounds, and
// kicks act only in the contact phase within reach. Feet come from the motion library's
// kinematics and kicks from its ball-effect table (the same ones the firmware plays).
#include "trot/sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "trot/motion/kinematics.hpp"
#include "trot/motion/leg_odometry.hpp"
#include "trot/motion/walk_engine.hpp"

using namespace trot;
using namespace trot::sim;

namespace {
constexpr double kDt = 0.005;

hal::JointTargets stand(float rotator = 0.0F) {
  hal::JointTargets t;
  for (std::size_t leg = 0; leg < 4; ++leg) {
    t.angles[3 + 3 * leg] = rotator;
    t.angles[3 + 3 * leg + 2] = 0.5F;
  }
  t.stiffness.fill(1.0F);
  return t;
}

World makeWorld(double slip = 0.0, double noise = 0.0) {
  WorldOptions o;
  o.slip = slip;
  o.gaitNoise = noise;
  o.kickDirectionSigmaRad = 0.0;
  o.kickSpeedSigma = 0.0;
  return World(loadField(defaultFieldPath()), o, 1);
}

std::array<Eigen::Vector3d, 4> feetOf(const World& w, int r) {
  return motion::footPositions(w.robotModel(), w.robot(r).angles);
}

hal::JointTargets playing(const char* name, std::uint16_t step) {
  hal::JointTargets t = stand();
  std::strncpy(t.motion.data(), name, t.motion.size() - 1);
  t.motionStep = step;
  return t;
}

void run(World& w, int steps) {
  for (int i = 0; i < steps; ++i) w.step(kDt);
}
}  // namespace

TEST(World, StillLegsDoNotMove) {
  World w = makeWorld(0.1, 0.2);
  const int r = w.addRobot(Uniform::Red, 1, -1000.0, 500.0, 0.3);
  w.placeBall(1500.0, 0.0);
  w.setTargets(r, stand());
  run(w, 200);  // the servos reach the stance (that is leg motion)
  const SimRobot start = w.robot(r);
  run(w, 400);
  EXPECT_NEAR(w.robot(r).x, start.x, 1e-3);
  EXPECT_NEAR(w.robot(r).y, start.y, 1e-3);
  EXPECT_NEAR(w.robot(r).theta, start.theta, 1e-4);
  double meanZ = 0.0;
  for (const auto& f : feetOf(w, r)) meanZ += f.z() / 4.0;
  EXPECT_NEAR(w.robot(r).bodyHeight, -meanZ, 1.0);
}

TEST(World, StanceFeetPushingBackMoveTheBodyForward) {
  World w = makeWorld();
  const int r = w.addRobot(Uniform::Red, 1, 0.0, -1000.0, 0.0);
  w.setTargets(r, stand(0.2F));
  run(w, 200);  // settle at the start of the stroke
  const double x0 = w.robot(r).x;
  const auto before = feetOf(w, r);
  w.setTargets(r, stand(-0.2F));
  run(w, 200);
  const auto after = feetOf(w, r);
  double stroke = 0.0;
  for (std::size_t l = 0; l < 4; ++l) stroke += (before[l].x() - after[l].x()) / 4.0;
  EXPECT_GT(stroke, 40.0);
  EXPECT_NEAR(w.robot(r).x - x0, stroke, 2.0);
  EXPECT_NEAR(w.robot(r).y, -1000.0, 1.0);
  // With slip the body covers less ground.
  World slippery = makeWorld(0.5);
  const int s = slippery.addRobot(Uniform::Red, 1, 0.0, -1000.0, 0.0);
  slippery.setTargets(s, stand(0.2F));
  run(slippery, 200);
  const double sx0 = slippery.robot(s).x;
  slippery.setTargets(s, stand(-0.2F));
  run(slippery, 200);
  EXPECT_NEAR(slippery.robot(s).x - sx0, stroke * 0.5, 2.0);
}

TEST(World, BallRollsSlowsAndRebounds) {
  World w = makeWorld();
  w.placeBall(2000.0, 0.0);
  // Kick it with a robot: the FC forward shot's contact phase (steps 24..65, point 235 mm ahead,
  // reach 50 mm, 1800 mm/s), ball within reach.
  const motion::KeyframeMotion* shot = w.motions().find("shot_fc_forward");
  ASSERT_NE(shot, nullptr);
  ASSERT_TRUE(shot->hasContact);
  const int r = w.addRobot(Uniform::Red, 1, 1800.0, 0.0, 0.0);
  w.placeBall(1800.0 + shot->effect.pointX, 0.0);
  w.setTargets(r, playing("shot_fc_forward", static_cast<std::uint16_t>(shot->contactFirst - 5)));
  run(w, 1);  // before contact: nothing happens
  EXPECT_LT(w.ballSpeed(), 1.0);
  w.setTargets(r, playing("shot_fc_forward", static_cast<std::uint16_t>(shot->contactFirst)));
  run(w, 1);
  EXPECT_NEAR(w.ballSpeed(), shot->effect.speedMmPerS, 50.0);
  EXPECT_EQ(w.robot(r).kicks, 1);
  // One kick per motion, however long the contact phase lasts.
  w.setTargets(r, playing("shot_fc_forward", static_cast<std::uint16_t>(shot->contactFirst + 1)));
  run(w, 1);
  EXPECT_EQ(w.robot(r).kicks, 1);
  // It reaches the yellow goal's back wall (x = 3000) and comes back, slowing down.
  double maxX = 0.0;
  for (int i = 0; i < 600; ++i) {
    w.step(kDt);
    maxX = std::max(maxX, w.ballX());
  }
  EXPECT_GT(maxX, 2800.0);
  EXPECT_LT(maxX, 3000.0);
  EXPECT_LT(w.ballX(), maxX - 50.0);
  run(w, 3000);
  EXPECT_LT(w.ballSpeed(), 10.0);
}

TEST(World, KickOutOfReachDoesNothing) {
  World w = makeWorld();
  const int r = w.addRobot(Uniform::Blue, 2, 0.0, 0.0, 0.0);
  w.placeBall(800.0, 0.0);
  const motion::KeyframeMotion* shot = w.motions().find("shot_fc_forward");
  ASSERT_NE(shot, nullptr);
  for (int s = 0; s < shot->totalSteps; ++s) {
    w.setTargets(r, playing("shot_fc_forward", static_cast<std::uint16_t>(s)));
    w.step(kDt);
  }
  EXPECT_EQ(w.robot(r).kicks, 0);
  EXPECT_NEAR(w.ballX(), 800.0, 1e-3);
}

TEST(World, UnknownMotionDoesNothing) {
  World w = makeWorld();
  const int r = w.addRobot(Uniform::Blue, 2, 0.0, 0.0, 0.0);
  w.placeBall(230.0, 0.0);
  for (std::uint16_t s = 0; s < 100; ++s) {
    w.setTargets(r, playing("kick_forward", s));  // not a motion of the library
    w.step(kDt);
  }
  EXPECT_EQ(w.robot(r).kicks, 0);
  EXPECT_NEAR(w.ballX(), 230.0, 1e-3);
}

TEST(World, ShotGoesAlongItsDirectionInTheFrameOfTheMotionStart) {
  World w = makeWorld();
  const motion::KeyframeMotion* shot = w.motions().find("shot_nl_left");
  ASSERT_NE(shot, nullptr);
  const double theta = 0.5;
  const int r = w.addRobot(Uniform::Red, 1, 0.0, 0.0, theta);
  const double c = std::cos(theta), s = std::sin(theta);
  w.placeBall(c * shot->effect.pointX - s * shot->effect.pointY, s * shot->effect.pointX + c * shot->effect.pointY);
  w.setTargets(r, playing("shot_nl_left", 0));
  run(w, 1);
  w.setTargets(r, playing("shot_nl_left", static_cast<std::uint16_t>(shot->contactFirst)));
  const double bx = w.ballX(), by = w.ballY();
  run(w, 20);
  EXPECT_EQ(w.robot(r).kicks, 1);
  const double heading = std::atan2(w.ballY() - by, w.ballX() - bx);
  EXPECT_NEAR(std::remainder(heading - theta - shot->effect.directionRad, 2 * 3.14159265358979), 0.0, 0.05);
}

TEST(World, TrapHoldsTheBallDuringItsContactPhase) {
  World w = makeWorld();
  const motion::KeyframeMotion* trap = w.motions().find("trap");
  ASSERT_NE(trap, nullptr);
  ASSERT_EQ(trap->effect.speedMmPerS, 0.0F);
  const int r = w.addRobot(Uniform::Red, 1, 0.0, 0.0, 0.0);
  w.setTargets(r, stand());
  run(w, 200);
  w.placeBall(trap->effect.pointX + 60.0, 0.0);
  for (int s = 0; s < trap->contactFirst; ++s) {
    w.setTargets(r, playing("trap", static_cast<std::uint16_t>(s)));
    w.step(kDt);
  }
  // A slow ball rolling at the robot is stopped in the contact phase and stays.
  w.setBallVelocity(-200.0, 0.0);
  for (int s = trap->contactFirst; s <= trap->contactLast; ++s) {
    w.setTargets(r, playing("trap", static_cast<std::uint16_t>(s)));
    w.step(kDt);
    EXPECT_LT(w.ballSpeed(), 10.0) << "step " << s;
  }
  EXPECT_EQ(w.lastTouch(), r);
}

namespace {
struct WalkResult {
  Pose2 commanded, legs, truth;  // walk odometry, leg odometry on the servo angles, the world's
};

// The walk engine's joints through the world's servos for `seconds` of `request`.
WalkResult walkInWorld(const Pose2& request, double seconds) {
  World w = makeWorld(0.0, 0.0);
  const int r = w.addRobot(Uniform::Red, 1, 0.0, 0.0, 0.0);
  motion::WalkEngine walk(w.robotModel(), motion::WalkParameters{});
  motion::LegOdometry legs(w.robotModel());
  hal::JointTargets t = stand();
  motion::JointArray a = walk.standPose();
  std::copy(a.begin(), a.end(), t.angles.begin());
  w.setTargets(r, t);
  run(w, 200);
  legs.update(w.robot(r).angles);
  const double x0 = w.robot(r).x, y0 = w.robot(r).y;
  double turned = 0.0, last = w.robot(r).theta;
  for (int i = 0; i < static_cast<int>(seconds / kDt); ++i) {
    walk.step(request, static_cast<float>(kDt), a);
    std::copy(a.begin(), a.end(), t.angles.begin());
    w.setTargets(r, t);
    w.step(kDt);
    legs.update(w.robot(r).angles);
    turned += std::remainder(w.robot(r).theta - last, 2.0 * 3.14159265358979);
    last = w.robot(r).theta;
  }
  WalkResult out;
  out.commanded = walk.odometry();
  out.legs = legs.odometry();
  out.truth = {static_cast<float>(w.robot(r).x - x0), static_cast<float>(w.robot(r).y - y0),
               static_cast<float>(turned)};
  return out;
}
}  // namespace

// The body follows the stance feet only: a swing foot low over the carpet (early and late in
// its swing) does not drag the body back, and the hind legs' longer stance (the body's pitch)
// does not count as a lift. Before, a straight walk made 68 % of the walk's stride and a
// sideways one turned by 0.55 rad in 6 s.
TEST(World, WalkingBodyFollowsItsStanceFeet) {
  const WalkResult fwd = walkInWorld({150.0F, 0.0F, 0.0F}, 6.0);
  // The servos' 30 ms lag rounds each touchdown: about 13 % of the stride is lost.
  EXPECT_GT(fwd.truth.x, 0.82 * fwd.commanded.x);
  EXPECT_LT(fwd.truth.x, 0.92 * fwd.commanded.x);
  EXPECT_NEAR(fwd.truth.y, 0.0, 5.0);
  EXPECT_NEAR(fwd.truth.theta, 0.0, 0.01);
  const WalkResult side = walkInWorld({0.0F, 120.0F, 0.0F}, 6.0);
  EXPECT_GT(side.truth.y, 0.82 * side.commanded.y);
  EXPECT_NEAR(side.truth.x, 0.0, 5.0);
  EXPECT_NEAR(side.truth.theta, 0.0, 0.01);
  const WalkResult turn = walkInWorld({0.0F, 0.0F, 1.0F}, 3.0);
  EXPECT_GT(turn.truth.theta, 0.82 * 2.8);  // the walk's odometry wraps; 2.8 rad asked (fade, acceleration)
  EXPECT_NEAR(turn.truth.x, 0.0, 5.0);
}

// The firmware's leg odometry on the joint angles is what the world does with them (no slip).
TEST(World, LegOdometryMatchesTheWorldsBodyMotion) {
  for (const Pose2& request : {Pose2{150.0F, 0.0F, 0.0F}, Pose2{250.0F, 0.0F, 0.0F}, Pose2{0.0F, 120.0F, 0.0F},
                               Pose2{0.0F, 0.0F, 0.8F}, Pose2{100.0F, 0.0F, 0.5F}}) {
    const WalkResult w = walkInWorld(request, 3.0);
    EXPECT_NEAR(w.legs.x, w.truth.x, 3.0 + 0.01 * std::abs(w.truth.x))
        << request.x << " " << request.y << " " << request.theta;
    EXPECT_NEAR(w.legs.y, w.truth.y, 3.0 + 0.01 * std::abs(w.truth.y))
        << request.x << " " << request.y << " " << request.theta;
    EXPECT_NEAR(w.legs.theta, w.truth.theta, 0.01) << request.x << " " << request.y << " " << request.theta;
  }
}

// The chest PSD sees a ball any part of which is in its ±0.15 rad cone: one held 60 mm beside the
// chest (its centre at 0.3 rad) reads its near surface; one 130 mm beside, out of the cone, is
// not seen.
TEST(World, ChestPsdSeesABallBesideTheChestWhosEdgeIsInTheBeam) {
  World w = makeWorld();
  const int r = w.addRobot(Uniform::Red, 2, 0.0, 0.0, 0.0);
  w.placeBall(190.0, 0.0);
  EXPECT_NEAR(w.chestRangeMm(r), 0.0, 1e-3);
  w.placeBall(190.0, 60.0);
  EXPECT_NEAR(w.chestRangeMm(r), std::hypot(190.0, 60.0) - 40.0 - 150.0, 1e-3);
  EXPECT_LT(w.chestRangeMm(r), 60.0);
  w.placeBall(190.0, -60.0);
  EXPECT_LT(w.chestRangeMm(r), 60.0);
  w.placeBall(190.0, 130.0);
  EXPECT_EQ(w.chestRangeMm(r), World::kChestPsdMaxMm);
  w.placeBall(-190.0, 0.0);  // behind
  EXPECT_EQ(w.chestRangeMm(r), World::kChestPsdMaxMm);
}
