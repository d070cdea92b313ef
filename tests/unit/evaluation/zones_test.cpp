// The ball-position histogram (thirds, NUbots' ten bins) and the offense ratio, on hand-made
// tracks, in each team's own frame.
#include <gtest/gtest.h>

#include "track.hpp"
#include "trot/evaluation/ball_zones.hpp"

namespace trot::evaluation {
namespace {
using testing::Track;

TEST(BallZones, SharesOfPlayingTimeInEachTeamsFrame) {
  // Field x: -2700..2700. Red defends +x, so the ball at x = -2000 is in red's attacking third.
  Track track;
  track.hold(-2000, 0, 3.0);
  track.hold(100, 0, 1.0);
  track.frame().playing = false;
  track.hold(2600, 0, 5.0);  // not play: not counted
  BallZones zones(Geometry{});
  testing::feed(zones, track);
  const BallZoneTimes& red = zones.times(0);
  const BallZoneTimes& blue = zones.times(1);
  EXPECT_NEAR(red.playingS, 4.0, 1e-9);
  const auto redThirds = red.thirdsShare();
  EXPECT_NEAR(redThirds[2], 0.75, 1e-9);
  EXPECT_NEAR(redThirds[1], 0.25, 1e-9);
  const auto blueThirds = blue.thirdsShare();
  EXPECT_NEAR(blueThirds[0], 0.75, 1e-9);
  EXPECT_NEAR(blueThirds[1], 0.25, 1e-9);
  // Red's frame: -2000 -> +2000, bin 8 of 0..9 (540 mm each); +100 -> -100, bin 4.
  const auto bins = red.binsShare();
  EXPECT_NEAR(bins[8], 0.75, 1e-9);
  EXPECT_NEAR(bins[4], 0.25, 1e-9);
  EXPECT_NEAR(blue.binsShare()[1], 0.75, 1e-9);
  // Offense: red 3 s in blue's half over 1 s in its own.
  ASSERT_TRUE(red.offenseRatio().has_value());
  EXPECT_NEAR(*red.offenseRatio(), 3.0, 1e-9);
  EXPECT_NEAR(*blue.offenseRatio(), 1.0 / 3.0, 1e-9);
}

TEST(BallZones, ABallBeyondTheGoalLineCountsInTheEndBinAndNoOwnHalfTimeMeansNoRatio) {
  Track track;
  track.hold(-2750, 0, 1.0);
  BallZones zones(Geometry{});
  testing::feed(zones, track);
  EXPECT_NEAR(zones.times(0).binsShare()[9], 1.0, 1e-9);
  EXPECT_NEAR(zones.times(1).binsShare()[0], 1.0, 1e-9);
  EXPECT_FALSE(zones.times(0).offenseRatio().has_value());
  EXPECT_NEAR(*zones.times(1).offenseRatio(), 0.0, 1e-9);
}

TEST(BallZones, EachTeamsFrameFollowsTheSideItDefendsWhenTheEndsChange) {
  Track track;
  track.hold(-2000, 0, 1.0);                // red attacks -x: its attacking third
  track.frame().ownGoalSign = {-1.0, 1.0};  // ends changed: red attacks +x now
  track.hold(-2000, 0, 1.0);                // red's own third
  BallZones zones(Geometry{});
  testing::feed(zones, track);
  const auto red = zones.times(0).thirdsShare();
  EXPECT_NEAR(red[0], 0.5, 1e-9);
  EXPECT_NEAR(red[2], 0.5, 1e-9);
  EXPECT_NEAR(*zones.times(0).offenseRatio(), 1.0, 1e-9);
}

}  // namespace
}  // namespace trot::evaluation
