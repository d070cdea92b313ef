// Dead-ball spells, ball-outs and possession on hand-made tracks.
#include <gtest/gtest.h>

#include "track.hpp"
#include "trot/evaluation/ball_outs.hpp"
#include "trot/evaluation/dead_ball.hpp"
#include "trot/evaluation/possession.hpp"

namespace trot::evaluation {
namespace {
using testing::Track;

TEST(DeadBall, ABallStillForFiveSecondsOrMoreIsASpell) {
  Track track;
  track.hold(1000, 500, 6.0);  // a spell of 6 s
  track.hold(1030, 500, 0.0);
  track.hold(1200, 500, 4.0);  // 4 s: too short
  track.hold(-500, 0, 2.5);
  track.hold(-520, 10, 3.0);      // within 50 mm of where it stopped: one spell of 5.5 s
  track.frame().playing = false;  // play stops: the spell is closed
  track.hold(-520, 10, 10.0);
  DeadBall dead;
  testing::feed(dead, track);
  dead.finish();
  ASSERT_EQ(dead.spells().size(), 2u);
  EXPECT_NEAR(dead.spells()[0].durationS, 6.0, 1e-6);
  EXPECT_NEAR(dead.spells()[0].x, 1000.0, 1e-9);
  EXPECT_NEAR(dead.spells()[0].startMatchTime, 0.0, 1e-6);
  EXPECT_NEAR(dead.spells()[1].durationS, 5.5, 1e-6);
  EXPECT_NEAR(dead.spells()[1].startMatchTime, 10.0, 1e-6);
  EXPECT_NEAR(dead.totalS(), 11.5, 1e-6);
  // Red defends +x: the ball at x = 1000 lay in red's half, at -500 in blue's.
  EXPECT_NEAR(dead.inOwnHalfS(0), 6.0, 1e-6);
  EXPECT_NEAR(dead.inOwnHalfS(1), 5.5, 1e-6);
}

TEST(DeadBall, ABallPutBackEndsTheSpell) {
  Track track;
  track.hold(0, 1750, 4.0);
  Frame& f = track.next();
  f.ballOut = true;
  track.push(f);
  track.hold(0, 1750, 4.0);
  DeadBall dead;
  testing::feed(dead, track);
  dead.finish();
  EXPECT_TRUE(dead.spells().empty());
}

// The ball rolls from (x, y) at (vx, vy) mm/s for 0.2 s, then the referee puts it back.
void rollOut(Track& track, int toucher, double x, double y, double vx, double vy) {
  track.touch(toucher);
  for (int n = 0; n < 20; ++n) {
    Frame& f = track.next();
    f.ballX = x + vx * n * testing::kDt, f.ballY = y + vy * n * testing::kDt;
    track.push(f);
  }
  Frame& f = track.next();
  f.ballOut = true;
  f.ballX = 0, f.ballY = 0;
  track.push(f);
}

TEST(BallOuts, WhoPutTheBallOutAndOverWhichLine) {
  Track track;
  rollOut(track, 0, 0, 1700, 0, 500);        // red over a side line at y = +1800
  rollOut(track, 0, 2600, 0, 500, 100);      // red over the +x end line: its own (it defends +x)
  rollOut(track, 2, 2600, -900, 500, 0);     // blue over the +x end line: its opponent's
  rollOut(track, 3, -2600, 1790, -500, 20);  // blue over the -x end line near the corner: its own
  BallOuts outs(Geometry{});
  testing::feed(outs, track);
  ASSERT_EQ(outs.outs().size(), 4u);
  EXPECT_EQ(outs.outs()[0].line, OutLine::Side);
  EXPECT_NEAR(outs.outs()[0].y, 1700 + 500 * 0.2, 1e-6);  // 19 steps rolled, one extrapolated
  EXPECT_EQ(outs.outs()[1].line, OutLine::OwnEnd);
  EXPECT_EQ(outs.outs()[2].line, OutLine::OpponentEnd);
  EXPECT_EQ(outs.outs()[2].player, 1);
  EXPECT_EQ(outs.outs()[3].line, OutLine::OwnEnd);
  const BallOutCounts red = outs.counts(0), blue = outs.counts(1);
  EXPECT_EQ(red.total, 2);
  EXPECT_EQ(red.sideLine, 1);
  EXPECT_EQ(red.ownEndLine, 1);
  EXPECT_EQ(blue.total, 2);
  EXPECT_EQ(blue.opponentEndLine, 1);
  EXPECT_EQ(blue.ownEndLine, 1);
  EXPECT_EQ(outs.byNobody(), 0);
}

TEST(Possession, NearestAndLastTouchAndBothAtOnce) {
  Track track(1, 1);
  track.robot(0, 100, 0);  // red, 100 mm from the ball
  track.robot(1, 400, 0);  // blue, 400 mm
  track.touch(1);
  track.hold(0, 0, 2.0);  // red nearest, blue touched last
  track.touch(0);
  track.hold(0, 0, 1.0);  // red nearest and touched last: red's possession
  track.robot(1, 50, 0);
  track.hold(0, 0, 1.0);  // blue nearest, red touched last
  Possession p;
  testing::feed(p, track);
  EXPECT_NEAR(p.playingS(), 4.0, 1e-9);
  EXPECT_NEAR(p.times(0).nearestS, 3.0, 1e-6);
  EXPECT_NEAR(p.times(1).nearestS, 1.0, 1e-6);
  EXPECT_NEAR(p.times(0).lastTouchS, 2.0, 1e-6);
  EXPECT_NEAR(p.times(1).lastTouchS, 2.0, 1e-6);
  EXPECT_NEAR(p.times(0).possessionS, 1.0, 1e-6);
  EXPECT_NEAR(p.times(1).possessionS, 0.0, 1e-6);
}

TEST(Possession, ATeamWithThreeRobotsAtTheBallIsCrowded) {
  Track track(3, 1);
  track.robot(0, 100, 0);
  track.robot(1, -100, 0);
  track.robot(2, 0, 3000);
  track.hold(0, 0, 1.0);  // two red robots near: not crowded
  track.robot(2, 0, 200);
  track.hold(0, 0, 3.0);  // three: crowded
  Possession p;
  testing::feed(p, track);
  EXPECT_NEAR(p.times(0).uncrowdedS, 1.0, 1e-6);
  EXPECT_NEAR(p.times(1).uncrowdedS, 4.0, 1e-6);
}

}  // namespace
}  // namespace trot::evaluation
