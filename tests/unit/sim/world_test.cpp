// Physics glue: legs move the body, still legs do not, the ball rolls, slows, rebounds, and
// kicks act only in the contact phase within reach.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "../../../platform/sim/src/body_kinematics.hpp"
#include "trot/sim/world.hpp"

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
  return World(loadField(defaultFieldPath()), o, 1);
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
  for (const auto& f : footPositions(w.robot(r).angles)) meanZ += f[2] / 4.0;
  EXPECT_NEAR(w.robot(r).bodyHeight, -meanZ, 1.0);
}

TEST(World, StanceFeetPushingBackMoveTheBodyForward) {
  World w = makeWorld();
  const int r = w.addRobot(Uniform::Red, 1, 0.0, -1000.0, 0.0);
  w.setTargets(r, stand(0.2F));
  run(w, 200);  // settle at the start of the stroke
  const double x0 = w.robot(r).x;
  const auto before = footPositions(w.robot(r).angles);
  w.setTargets(r, stand(-0.2F));
  run(w, 200);
  const auto after = footPositions(w.robot(r).angles);
  double stroke = 0.0;
  for (std::size_t l = 0; l < 4; ++l) stroke += (before[l][0] - after[l][0]) / 4.0;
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
  // Kick it with a robot: the forward kick's contact phase, ball within reach.
  const int r = w.addRobot(Uniform::Red, 1, 1800.0, 0.0, 0.0);
  w.placeBall(1990.0, 0.0);
  hal::JointTargets t = stand();
  std::strncpy(t.motion.data(), "kick_forward", t.motion.size() - 1);
  t.motionStep = 5;  // before contact: nothing happens
  w.setTargets(r, t);
  run(w, 1);
  EXPECT_LT(w.ballSpeed(), 1.0);
  t.motionStep = 25;
  w.setTargets(r, t);
  run(w, 1);
  EXPECT_GT(w.ballSpeed(), 1500.0);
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
  hal::JointTargets t = stand();
  std::strncpy(t.motion.data(), "kick_forward", t.motion.size() - 1);
  for (std::uint16_t s = 0; s < 60; ++s) {
    t.motionStep = s;
    w.setTargets(r, t);
    w.step(kDt);
  }
  EXPECT_EQ(w.robot(r).kicks, 0);
  EXPECT_NEAR(w.ballX(), 800.0, 1e-3);
}
