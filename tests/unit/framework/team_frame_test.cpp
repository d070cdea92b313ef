// The team frame: the field frame for a team defending the goal at -x, turned by pi for one
// defending +x; the turn is its own inverse. Which side a team defends comes from the
// GameController's packet (trot/protocol/gamecontroller.hpp): our place in teams[] at the venue.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "trot/protocol/gamecontroller.hpp"
#include "trot/representations/game.hpp"

namespace trot {
namespace {

GameState defending(float ownGoalSign) {
  GameState g;
  g.ownGoalSign = ownGoalSign;
  return g;
}

TEST(TeamFrame, TheSideFollowsThePlaceInThePacketOrTheColourRule) {
  namespace gc = protocol::gc;
  EXPECT_EQ(gc::ownGoalSignByIndex(0, -1.0), -1.0);  // listed first at a venue where that is the sky-blue goal
  EXPECT_EQ(gc::ownGoalSignByIndex(1, -1.0), 1.0);
  EXPECT_EQ(gc::ownGoalSignByIndex(1, 1.0), -1.0);
  EXPECT_EQ(gc::ownGoalSignByColour(gc::kColourRed), 1.0);
  EXPECT_EQ(gc::ownGoalSignByColour(gc::kColourBlue), -1.0);
  EXPECT_EQ(gc::ownGoalSignByColour(gc::kColourBlack), -1.0);
  EXPECT_EQ(gc::colourName(gc::kColourGray), "gray");
  EXPECT_EQ(gc::colourName(42), "unknown");
}

TEST(TeamFrame, DefendingMinusXTheTeamFrameIsTheFieldFrame) {
  const TeamFrame frame = teamFrameOf(defending(-1.0F));
  const Pose2 p = frame.pose({1200.0F, -300.0F, 0.5F});
  EXPECT_FLOAT_EQ(p.x, 1200.0F);
  EXPECT_FLOAT_EQ(p.y, -300.0F);
  EXPECT_FLOAT_EQ(p.theta, 0.5F);
}

TEST(TeamFrame, DefendingPlusXTheFrameIsTurnedByPi) {
  const TeamFrame frame = teamFrameOf(defending(1.0F));
  // The own goal (+2700, 0) on the field is at -2700 in the team frame.
  const Vec2 ownGoal = frame.point({2700.0F, 0.0F});
  EXPECT_FLOAT_EQ(ownGoal.x, -2700.0F);
  EXPECT_FLOAT_EQ(ownGoal.y, 0.0F);
  // A robot at the +x end facing -x (towards the goal it attacks) faces +x in its frame.
  const Pose2 p = frame.pose({2000.0F, 500.0F, std::numbers::pi_v<float>});
  EXPECT_FLOAT_EQ(p.x, -2000.0F);
  EXPECT_FLOAT_EQ(p.y, -500.0F);
  EXPECT_NEAR(p.theta, 0.0F, 1e-6F);
  const Vec2 v = frame.vector({100.0F, -20.0F});
  EXPECT_FLOAT_EQ(v.x, -100.0F);
  EXPECT_FLOAT_EQ(v.y, 20.0F);
}

TEST(TeamFrame, TurningTwiceGivesTheFieldPoseBack) {
  const TeamFrame frame = teamFrameOf(defending(1.0F));
  for (float theta : {-3.1F, -1.0F, 0.0F, 0.7F, 3.1F}) {
    const Pose2 field{-850.0F, 1320.0F, theta};
    const Pose2 team = frame.pose(field);
    EXPECT_LE(std::fabs(team.theta), std::numbers::pi_v<float>);
    const Pose2 back = frame.pose(team);
    EXPECT_FLOAT_EQ(back.x, field.x);
    EXPECT_FLOAT_EQ(back.y, field.y);
    EXPECT_NEAR(back.theta, theta, 1e-6F);
  }
}

}  // namespace
}  // namespace trot
