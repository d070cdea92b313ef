// Receptions in a match, on the simulator's World: a ball another robot touched rolls at a robot
// (an arrival), which plays the trap and the pre-judgment; held when the chest range says so.
#include "trot/evaluation/receptions.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "trot/framework/field_model.hpp"

namespace trot::evaluation {
namespace {

constexpr double kDt = 0.005;  // one step of the trap motion per world step

struct Pass {
  sim::World world{loadField(defaultFieldPath()), sim::WorldOptions{}, 1};
  ReceptionTally tally{2};
  int kicker = world.addRobot(sim::Uniform::Red, 2, -1200.0, 0.0, 0.0);
  int receiver = world.addRobot(sim::Uniform::Red, 3, 0.0, 0.0, std::numbers::pi);  // faces the kicker
  double t = 0.0;

  // The ball leaves the kicker's front towards the receiver.
  Pass() {
    world.placeBall(-1200.0 + 128.0, 0.0);
    world.setBallVelocity(1500.0, 0.0);
    step();
  }
  void step() {
    world.step(kDt);
    t += kDt;
    tally.add(world, true, t);
  }
  double ahead() const { return world.robot(receiver).x - world.ballX(); }
  void play(const char* name, int steps) {
    hal::JointTargets targets{};
    std::snprintf(targets.motion.data(), targets.motion.size(), "%s", name);
    for (int s = 0; s < steps; ++s) {
      targets.motionStep = static_cast<std::uint16_t>(s);
      world.setTargets(receiver, targets);
      step();
    }
  }
  // Waits until the ball is `mm` ahead of the receiver's centre, then traps and judges.
  void trapAt(double mm) {
    for (int i = 0; i < 2000 && ahead() > mm; ++i) step();
    play("trap", 60);
    play("prejudge", 10);
    play("", 5);
  }
};

TEST(Receptions, AWellTimedTrapAfterAnArrivalIsCaught) {
  Pass p;
  ASSERT_EQ(p.world.lastTouch(), p.kicker);
  p.trapAt(380.0);
  const auto r = p.tally.robotJson(p.receiver);
  EXPECT_EQ(r["arrivals"], 1) << r.dump();
  EXPECT_EQ(r["traps"], 1);
  EXPECT_EQ(r["held"], 1);
  EXPECT_EQ(r["caught"], 1);
  EXPECT_EQ(p.tally.robotJson(p.kicker)["arrivals"], 0);  // its own kick is no arrival
  EXPECT_EQ(p.tally.teamJson(p.world, sim::Uniform::Red)["caught"], 1);
  EXPECT_EQ(p.tally.teamJson(p.world, sim::Uniform::Blue)["caught"], 0);
}

TEST(Receptions, ATrapFarTooEarlyHoldsNothing) {
  Pass p;
  p.trapAt(1100.0);
  const auto r = p.tally.robotJson(p.receiver);
  EXPECT_EQ(r["traps"], 1) << r.dump();
  EXPECT_EQ(r["held"], 0);
  EXPECT_EQ(r["caught"], 0);
}

}  // namespace
}  // namespace trot::evaluation
