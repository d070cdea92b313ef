// The receive skill's attempts on the simulator's World: a ball another robot kicked rolls at a
// robot whose skill faces it, traps at some moment and judges; the log classifies each attempt
// from the world's truth.
#include "trot/evaluation/trap_attempts.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "trot/evaluation/receptions.hpp"
#include "trot/framework/field_model.hpp"

namespace trot::evaluation {
namespace {

constexpr double kDt = 0.005;  // one step of the trap motion per world step
constexpr int kStepsPerFrame = 8;

struct Pass {
  sim::World world{loadField(defaultFieldPath()), sim::WorldOptions{}, 1};
  ReceptionTally tally{2};
  TrapAttemptLog log{2};
  int kicker = world.addRobot(sim::Uniform::Red, 2, -1200.0, 0.0, 0.0);
  int receiver = world.addRobot(sim::Uniform::Red, 3, 0.0, 0.0, std::numbers::pi);  // faces the kicker
  double t = 0.0;
  int steps = 0;
  int arrivals = 0;
  ReceiveState state = ReceiveState::Off;

  // The ball leaves the kicker's front towards the receiver, `side` mm beside its axis.
  explicit Pass(double side = 0.0, double speed = 1500.0) {
    world.placeBall(-1200.0 + 128.0, side);
    world.setBallVelocity(speed, 0.0);
    step();
  }
  void step() {
    if (steps % kStepsPerFrame == 0) {
      TrapBelief b;
      b.state = state;
      b.seen = true;
      b.xMm = world.robot(receiver).x - world.ballX() - TrapAttemptLog::kChestMm;
      log.decide(world, receiver, b, t);
    }
    world.step(kDt);
    t += kDt;
    ++steps;
    tally.add(world, true, t);
    const int now = tally.arrivals(receiver);
    log.step(world, receiver, now != arrivals, t);
    arrivals = now;
  }
  double ahead() const { return world.robot(receiver).x - world.ballX(); }
  void play(const char* name, int n) {
    hal::JointTargets targets{};
    std::snprintf(targets.motion.data(), targets.motion.size(), "%s", name);
    for (int s = 0; s < n; ++s) {
      targets.motionStep = static_cast<std::uint16_t>(s);
      world.setTargets(receiver, targets);
      step();
    }
  }
  void waitUntilAhead(double mm) {
    for (int i = 0; i < 2000 && ahead() > mm; ++i) step();
  }
  // The skill faces from now on, traps once the ball is `mm` ahead, judges and finishes.
  void trapAt(double mm) {
    state = ReceiveState::Face;
    for (int i = 0; i < kStepsPerFrame; ++i) step();  // the skill's first decision
    waitUntilAhead(mm);
    state = ReceiveState::Trap;
    play("trap", 60);
    state = ReceiveState::Judge;
    play("prejudge", 10);
    state = ReceiveState::Finish;
    play("", 5);
    state = ReceiveState::Off;
    play("", 5);
  }
  const TrapAttempt& only() const {
    EXPECT_EQ(log.attempts().size(), 1U);
    return log.attempts().front();
  }
};

TEST(TrapAttempts, AWellTimedTrapIsCaughtAndItsDecisionsAreLogged) {
  Pass p;
  p.trapAt(380.0);
  const TrapAttempt& a = p.only();
  EXPECT_EQ(a.cause, TrapCause::Caught) << trapCauseName(a.cause);
  EXPECT_GE(a.trapS, 0.0);
  EXPECT_GT(a.reachS, a.trapS + TrapAttemptLog::kContactStartS - 0.05);
  EXPECT_TRUE(a.heldByWorld);
  ASSERT_FALSE(p.log.decisions().empty());
  EXPECT_TRUE(p.log.decisions().back().trap);  // the last decision before the trap said trap
  // The belief here is the truth: x as the robot saw it equals the true x, and the true dx is the
  // ball's approach per 40 ms (1500 mm/s, slowed by rolling friction).
  const TrapDecision& d = p.log.decisions().back();
  EXPECT_NEAR(d.xMm, d.trueXMm, 1e-6);
  EXPECT_LT(d.trueDxMm, -40.0);
  EXPECT_GT(d.trueDxMm, -60.0);
  const auto team = p.log.teamJson(p.world, sim::Uniform::Red);
  EXPECT_EQ(team["attempts"], 1) << team.dump();
  EXPECT_EQ(team["causes"]["caught"], 1);
  EXPECT_EQ(team["not_handed_over"], 0);
}

TEST(TrapAttempts, ATrapFarTooEarlyIsTooEarly) {
  Pass p;
  p.trapAt(950.0);
  EXPECT_EQ(p.only().cause, TrapCause::TooEarly) << trapCauseName(p.only().cause);
  EXPECT_TRUE(p.only().judged);  // and found empty
  EXPECT_GT(p.only().chestMm, ReceptionTally::kHeldMm);
}

TEST(TrapAttempts, ATrapAfterTheBallHitTheChestIsTooLate) {
  Pass p;
  p.trapAt(60.0);  // the ball bounces off the body before the trap starts
  EXPECT_EQ(p.only().cause, TrapCause::TooLate) << trapCauseName(p.only().cause);
  EXPECT_GE(p.only().touchS, 0.0);
}

TEST(TrapAttempts, ABallPassingBesideIsOffAxis) {
  Pass p(200.0);
  p.trapAt(300.0);
  EXPECT_EQ(p.only().cause, TrapCause::OffAxis) << trapCauseName(p.only().cause);
  EXPECT_GT(std::abs(p.only().sideAtClosestMm), TrapAttemptLog::kReachMm);
}

TEST(TrapAttempts, AHeldBallBesideTheChestPsdIsPsdMissed) {
  Pass p(85.0);  // within the trap's reach, the ball wholly outside the chest PSD's cone
  p.trapAt(380.0);
  const TrapAttempt& a = p.only();
  EXPECT_TRUE(a.heldByWorld);
  EXPECT_GT(a.chestMm, ReceptionTally::kHeldMm);
  EXPECT_EQ(a.cause, TrapCause::PsdMissed) << trapCauseName(a.cause);
}

TEST(TrapAttempts, AnArrivalNobodyReceivesIsNotHandedOver) {
  Pass p;
  for (int i = 0; i < 600; ++i) p.step();  // 3 s, the skill never runs
  EXPECT_TRUE(p.log.attempts().empty());
  const auto team = p.log.teamJson(p.world, sim::Uniform::Red);
  EXPECT_EQ(team["arrivals"], 1) << team.dump();
  EXPECT_EQ(team["not_handed_over"], 1);
}

}  // namespace
}  // namespace trot::evaluation
