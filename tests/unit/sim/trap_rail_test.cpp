// The simulator's trap training equipment (ch. 4.2-4.3): whether a trap holds the ball depends on
// the ball's speed and on the trap's timing, through sim::World's hold and the real motions.
#include "trot/sim/trap_rail.hpp"

#include <gtest/gtest.h>

#include <array>

namespace trot::sim {
namespace {

struct Counts {
  std::array<int, 5> n{};
  int operator[](TrapOutcome o) const { return n[static_cast<std::size_t>(o)]; }
};

// `kicker` kicks; the receiver traps once the approaching ball is within `trapAtMm` of its chest
// (true distance; < 0: never). After each try robot 0 fetches the ball.
Counts tries(const TrapRailOptions& o, double trapAtMm, int n, int kicker = 0) {
  TrapRail rail(o, 5);
  Counts c;
  for (int i = 0; i < n; ++i) {
    rail.kick(kicker);
    const int receiver = rail.partner(kicker);
    TrapOutcome out = TrapOutcome::None;
    for (int step = 0; step < 2000 && out == TrapOutcome::None; ++step) {
      const TrapView v = rail.view(receiver);
      out = trapAtMm >= 0.0 && v.trueSpeed > 0.0 && v.trueX <= trapAtMm ? rail.trap(receiver) : rail.ready(receiver);
    }
    ++c.n[static_cast<std::size_t>(out)];
    rail.fetch(0);
  }
  return c;
}

TEST(TrapRail, AWellTimedTrapHoldsTheReturningBall) {
  const Counts c = tries(TrapRailOptions{}, 100.0, 40);
  EXPECT_GE(c[TrapOutcome::Held], 28) << "failed " << c[TrapOutcome::Failed] << " stopped " << c[TrapOutcome::Stopped];
}

TEST(TrapRail, ATrapFarTooEarlyLosesTheBall) {
  const Counts c = tries(TrapRailOptions{}, 600.0, 40);
  EXPECT_LE(c[TrapOutcome::Held], 2);
  EXPECT_GE(c[TrapOutcome::Failed], 30);
}

TEST(TrapRail, WithoutATrapTheBallHitsTheRobot) {
  const Counts c = tries(TrapRailOptions{}, -1.0, 40);
  EXPECT_EQ(c[TrapOutcome::Held], 0);
  EXPECT_GE(c[TrapOutcome::Collision], 25);
}

TEST(TrapRail, ASlowBallStopsShortAndCannotBeHeld) {
  TrapRailOptions o;
  o.kickMinMmS = o.kickMaxMmS = 520.0;
  o.nearMm = o.farMm = 800.0;
  const Counts c = tries(o, 100.0, 20);
  EXPECT_EQ(c[TrapOutcome::Held], 0);
  EXPECT_EQ(c[TrapOutcome::Stopped], 20);
}

TEST(TrapRail, AFastPassBouncesOffUnlessTheHoldTakesAnySpeed) {
  TrapRailOptions o;
  o.robots = 2;
  o.kickMinMmS = o.kickMaxMmS = 2000.0;
  o.nearMm = o.farMm = 800.0;
  const Counts limited = tries(o, 350.0, 30);
  o.holdMaxSpeedMmS = 0.0;  // the world's default: a hold takes any ball in reach
  const Counts any = tries(o, 350.0, 30);
  EXPECT_EQ(limited[TrapOutcome::Held], 0);
  EXPECT_GE(any[TrapOutcome::Held], 15);
}

}  // namespace
}  // namespace trot::sim
