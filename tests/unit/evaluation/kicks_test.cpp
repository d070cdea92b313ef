// Shots and passes on hand-made tracks. Red (robots 0, 1) defends +x and attacks the -x goal;
// blue (robots 2, 3) the other way. The ball's damping is 0.5/s, so a ball at v mm/s rolls
// about 2v mm.
#include "trot/evaluation/kicks.hpp"

#include <gtest/gtest.h>

#include "track.hpp"

namespace trot::evaluation {
namespace {
using testing::Track;

KickTracker tracker() { return KickTracker(Geometry{}, KickOptions{}); }

TEST(Kicks, AKickStraightAtTheGoalIsAShotOnTarget) {
  Track track;
  track.robot(0, -1400, 0);
  track.hold(-1500, 0, 0.2);
  track.kick(0, -2000, 0, 0.5);
  KickTracker k = tracker();
  testing::feed(k, track);
  EXPECT_EQ(k.counts(0).kicks, 1);
  EXPECT_EQ(k.counts(0).shotsOnTarget, 1);
  EXPECT_EQ(k.counts(0).shotsOffTarget, 0);
  EXPECT_EQ(k.counts(1).shots(), 0);
  ASSERT_EQ(k.shots().size(), 1u);
  EXPECT_NEAR(k.shots()[0].crossY, 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(k.shots()[0].x, -1500.0);
}

TEST(Kicks, AKickJustWideOfThePostIsAShotOffTarget) {
  // From (-1500, 0) to the line at x = -2700: 1200 mm along, 550 mm across (the post at 400).
  Track track;
  track.hold(-1500, 0, 0.1);
  track.kick(0, -1200 * 2, 550 * 2, 0.5);
  KickTracker k = tracker();
  testing::feed(k, track);
  EXPECT_EQ(k.counts(0).shotsOnTarget, 0);
  EXPECT_EQ(k.counts(0).shotsOffTarget, 1);
  EXPECT_NEAR(k.shots()[0].crossY, -550.0, 1.0);  // the team's frame turns y too
}

TEST(Kicks, WideWeakAndBackwardKicksAreNoShots) {
  Track wide;
  wide.hold(-1500, 0, 0.1);
  wide.kick(0, -1200 * 2, 900 * 2, 0.5);  // 900 mm across: far from the post
  Track weak;
  weak.hold(-1500, 0, 0.1);
  weak.kick(0, -300, 0, 0.5);  // rolls about 600 mm of the 1200
  Track backward;
  backward.hold(-1500, 0, 0.1);
  backward.kick(0, 2000, 0, 0.5);  // towards its own goal
  for (const Track* t : {&wide, &weak, &backward}) {
    KickTracker k = tracker();
    testing::feed(k, *t);
    EXPECT_EQ(k.counts(0).kicks, 1);
    EXPECT_EQ(k.counts(0).shots(), 0);
  }
}

TEST(Kicks, BlueShootsAtThePlusXGoal) {
  Track track;
  track.hold(1500, 100, 0.1);
  track.kick(2, 2000, 0, 0.5);
  KickTracker k = tracker();
  testing::feed(k, track);
  EXPECT_EQ(k.counts(1).shotsOnTarget, 1);
  EXPECT_EQ(k.counts(0).shots(), 0);
}

TEST(Kicks, AShotIntoTheGoalIsJudgedFromTheStepBeforeTheBallIsPutBack) {
  // The ball crosses the line after 0.05 s and the referee puts it on the spot in that step.
  Track track;
  track.hold(-2600, 300, 0.1);
  track.kick(0, -2000, -2000, 0.05);
  Frame& f = track.next();
  f.goal = true;
  f.ballX = 0, f.ballY = 0;
  track.push(f);
  KickTracker k = tracker();
  testing::feed(k, track);
  ASSERT_EQ(k.shots().size(), 1u);
  EXPECT_TRUE(k.shots()[0].onTarget);
  EXPECT_NEAR(k.shots()[0].crossY, -200.0, 1.0);
}

TEST(Kicks, AKickToATeamMateWhoTouchesTheBallNextIsAPassCatch) {
  Track track;
  track.robot(0, 0, 0);
  track.robot(1, -1000, 0);
  track.hold(-100, 0, 0.1);
  track.kick(0, -1000, 0, 0.8);  // reaches (-900, 0)
  track.touch(1);
  track.hold(-900, 0, 0.2);
  KickTracker k = tracker();
  testing::feed(k, track);
  k.finish();
  EXPECT_EQ(k.counts(0).passCatch, 1);
  EXPECT_EQ(k.counts(0).passNear, 0);
}

TEST(Kicks, AnOpponentTouchingFirstMakesItNoCatchButANearPassWhenTheMateCameClose) {
  Track near;
  near.robot(0, 0, 0);
  near.robot(1, -1200, 300);  // 15 degrees off the kick's line
  near.hold(-100, 0, 0.1);
  near.kick(0, -1000, 0, 0.5);  // the ball at (-600, 0)
  near.robot(1, -800, 100);     // the mate runs at it: within 350 mm
  near.hold(-650, 0, 0.1);
  near.touch(2);  // but blue gets there first
  near.hold(-650, 0, 0.1);
  KickTracker k = tracker();
  testing::feed(k, near);
  k.finish();
  EXPECT_EQ(k.counts(0).passCatch, 0);
  EXPECT_EQ(k.counts(0).passNear, 1);

  Track away;  // the same, but the mate stays where it was
  away.robot(0, 0, 0);
  away.robot(1, -1200, 300);
  away.hold(-100, 0, 0.1);
  away.kick(0, -1000, 0, 0.5);
  away.hold(-650, 0, 0.1);
  away.touch(2);
  away.hold(-650, 0, 0.1);
  KickTracker k2 = tracker();
  testing::feed(k2, away);
  k2.finish();
  EXPECT_EQ(k2.counts(0).passCatch, 0);
  EXPECT_EQ(k2.counts(0).passNear, 0);
}

TEST(Kicks, AKickAwayFromEveryMateIsNoNearPassEvenWhenOneWalksToTheBall) {
  Track track;
  track.robot(0, 0, 0);
  track.robot(1, 0, 1500);  // beside the kicker: 90 degrees off the kick
  track.hold(-100, 0, 0.1);
  track.kick(0, -1000, 0, 0.5);
  track.robot(1, -600, 200);  // walks to the ball
  track.hold(-650, 0, 0.2);
  track.touch(3);
  track.hold(-650, 0, 0.1);
  KickTracker k = tracker();
  testing::feed(k, track);
  k.finish();
  EXPECT_EQ(k.counts(0).passNear, 0);
  EXPECT_EQ(k.counts(0).passCatch, 0);
}

TEST(Kicks, APassWindowClosesAfterFourSeconds) {
  Track track;
  track.robot(0, 0, 0);
  track.robot(1, -1000, 0);
  track.hold(-100, 0, 0.1);
  track.kick(0, -200, 0, 4.5);  // slow roll, the mate touches only after the window
  track.touch(1);
  track.hold(-1000, 0, 0.1);
  KickTracker k = tracker();
  testing::feed(k, track);
  k.finish();
  EXPECT_EQ(k.counts(0).passCatch, 0);
}

}  // namespace
}  // namespace trot::evaluation
