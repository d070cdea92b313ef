// The passing drill's episodes on the simulator's World: where it places the receiver and the
// ball, where it aims, when a pass ends and what its result is, and that a seed fixes the passes.
#include "trot/evaluation/pass_drill.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "trot/framework/field_model.hpp"

namespace trot::evaluation {
namespace {

constexpr double kDt = 0.005;
constexpr int kStepsPerFrame = 8;

PassDrillOptions fewPasses(int n) {
  PassDrillOptions o;
  o.passes = n;
  o.aimSigmaMm = 0.0;
  return o;
}

// One receiver; `trapAtMm` > 0: its skill faces every ball rolling at it and traps once the ball
// is that far ahead (the truth standing in for its ball model); 0: it never receives.
struct Drill {
  sim::World world{loadField(defaultFieldPath()), sim::WorldOptions{}, 1};
  int receiver = world.addRobot(sim::Uniform::Red, 2, 0.0, 0.0, 0.0);
  TrapAttemptLog log{1};
  PassDrill drill;
  double t = 0.0;
  int steps = 0;
  double trapAtMm;
  int motionStep = -1;  // of trap (0-59) then prejudge (60-69)

  Drill(const PassDrillOptions& o, std::uint64_t seed, double trapAt) : drill(o, seed, 0), trapAtMm(trapAt) {}

  double ahead() const {
    const sim::SimRobot& r = world.robot(receiver);
    return std::cos(r.theta) * (world.ballX() - r.x) + std::sin(r.theta) * (world.ballY() - r.y);
  }
  ReceiveState skill() {
    if (motionStep >= 0) return motionStep < 60 ? ReceiveState::Trap : ReceiveState::Judge;
    const bool rolling = world.ballSpeed() > 300.0 && ahead() > 0.0 && ahead() < 2500.0;
    if (trapAtMm <= 0.0 || !rolling) return ReceiveState::Off;
    if (ahead() < trapAtMm) motionStep = 0;
    return motionStep >= 0 ? ReceiveState::Trap : ReceiveState::Face;
  }
  void move() {
    hal::JointTargets targets{};
    if (motionStep >= 0) {
      std::snprintf(targets.motion.data(), targets.motion.size(), "%s", motionStep < 60 ? "trap" : "prejudge");
      targets.motionStep = static_cast<std::uint16_t>(motionStep < 60 ? motionStep : motionStep - 60);
      motionStep = motionStep + 1 < 70 ? motionStep + 1 : -1;
    }
    world.setTargets(receiver, targets);
  }
  void run(int maxSteps = 200000) {
    for (; steps < maxSteps && !drill.done(); ++steps) {
      drill.step(world, log, t);
      if (steps % kStepsPerFrame == 0) {
        TrapBelief b;
        b.state = skill();
        b.seen = true;
        b.xMm = ahead() - TrapAttemptLog::kChestMm;
        log.decide(world, receiver, b, t);
      }
      move();
      world.step(kDt);
      t += kDt;
      log.step(world, receiver, false, t);
    }
  }
};

TEST(PassDrill, PassesAtARobotThatNeverReceivesAreNotHandedOver) {
  const PassDrillOptions o = fewPasses(3);
  Drill d(o, 1, 0.0);
  d.run();
  ASSERT_TRUE(d.drill.done());
  ASSERT_EQ(d.drill.passes().size(), 3U);
  for (const PassRecord& p : d.drill.passes()) {
    EXPECT_EQ(p.result, PassResult::NotHandedOver);
    EXPECT_EQ(p.attempt, -1);
    EXPECT_GE(p.distanceMm, o.nearMm);
    EXPECT_LE(p.distanceMm, o.farMm);
    EXPECT_GE(p.speedMmS, o.speedMinMmS);
    EXPECT_LE(p.speedMmS, o.speedMaxMmS);
    EXPECT_GT(p.endS, p.launchS);
  }
  EXPECT_GE(d.drill.passes().front().launchS, o.settleS - 1e-9);  // the ball lay still first
  const auto s = d.drill.summary();
  EXPECT_EQ(s["passes"], 3);
  EXPECT_EQ(s["results"]["not_handed_over"], 3);
  EXPECT_EQ(s["caught_per_100"], 0.0);
}

TEST(PassDrill, APassAimedAtTheChestThatIsTrappedInTimeIsCaught) {
  PassDrillOptions o = fewPasses(4);
  o.speedMinMmS = 1500.0;  // still rolling when it reaches the robot
  Drill d(o, 2, 380.0);
  d.run();
  ASSERT_TRUE(d.drill.done());
  int caught = 0;
  for (const PassRecord& p : d.drill.passes()) {
    ASSERT_GE(p.attempt, 0) << "pass " << p.pass << " was not received";
    EXPECT_EQ(static_cast<int>(p.result),
              static_cast<int>(d.log.attempts()[static_cast<std::size_t>(p.attempt)].cause));
    caught += p.result == PassResult::Caught ? 1 : 0;
  }
  EXPECT_GE(caught, 2) << d.drill.summary().dump();
  EXPECT_EQ(d.drill.summary()["caught"], caught);
}

TEST(PassDrill, ASeedFixesThePasses) {
  Drill a(fewPasses(3), 5, 0.0), b(fewPasses(3), 5, 0.0), c(fewPasses(3), 6, 0.0);
  a.run();
  b.run();
  c.run();
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a.drill.passes()[i].distanceMm, b.drill.passes()[i].distanceMm);
    EXPECT_EQ(a.drill.passes()[i].speedMmS, b.drill.passes()[i].speedMmS);
    EXPECT_EQ(a.drill.passes()[i].launchS, b.drill.passes()[i].launchS);
  }
  EXPECT_NE(a.drill.passes()[0].distanceMm, c.drill.passes()[0].distanceMm);
}

TEST(PassDrill, OptionsOutOfRangeAreRefusedByName) {
  PassDrillOptions o;
  o.passes = 0;
  EXPECT_THROW(checkPassDrillOptions(o), std::invalid_argument);
  o = PassDrillOptions{};
  o.farMm = o.nearMm - 1.0;
  try {
    checkPassDrillOptions(o);
    FAIL() << "near > far accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("near/far"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace trot::evaluation
