// The team frame: which goal a team attacks follows its GameController colour, and the turn
// between field and team frame is its own inverse.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "trot/representations/game.hpp"

namespace trot {
namespace {

GameState withColour(std::uint8_t colour) {
  GameState g;
  g.ourColour = colour;
  return g;
}

TEST(TeamFrame, BlueDefendsMinusXSoItsTeamFrameIsTheFieldFrame) {
  EXPECT_EQ(protocol::gc::ownGoalSign(protocol::gc::kColourBlue), -1.0);
  const TeamFrame blue = teamFrameOf(withColour(protocol::gc::kColourBlue));
  const Pose2 p = blue.pose({1200.0F, -300.0F, 0.5F});
  EXPECT_FLOAT_EQ(p.x, 1200.0F);
  EXPECT_FLOAT_EQ(p.y, -300.0F);
  EXPECT_FLOAT_EQ(p.theta, 0.5F);
}

TEST(TeamFrame, RedDefendsPlusXSoItsFrameIsTurnedByPi) {
  EXPECT_EQ(protocol::gc::ownGoalSign(protocol::gc::kColourRed), 1.0);
  const TeamFrame red = teamFrameOf(withColour(protocol::gc::kColourRed));
  // Red's own goal (+2700, 0) on the field is at -2700 in its team frame.
  const Vec2 ownGoal = red.point({2700.0F, 0.0F});
  EXPECT_FLOAT_EQ(ownGoal.x, -2700.0F);
  EXPECT_FLOAT_EQ(ownGoal.y, 0.0F);
  // A red robot at the +x end facing -x (towards the goal it attacks) faces +x in its frame.
  const Pose2 p = red.pose({2000.0F, 500.0F, std::numbers::pi_v<float>});
  EXPECT_FLOAT_EQ(p.x, -2000.0F);
  EXPECT_FLOAT_EQ(p.y, -500.0F);
  EXPECT_NEAR(p.theta, 0.0F, 1e-6F);
  const Vec2 v = red.vector({100.0F, -20.0F});
  EXPECT_FLOAT_EQ(v.x, -100.0F);
  EXPECT_FLOAT_EQ(v.y, 20.0F);
}

TEST(TeamFrame, TurningTwiceGivesTheFieldPoseBack) {
  const TeamFrame red = teamFrameOf(withColour(protocol::gc::kColourRed));
  for (float theta : {-3.1F, -1.0F, 0.0F, 0.7F, 3.1F}) {
    const Pose2 field{-850.0F, 1320.0F, theta};
    const Pose2 team = red.pose(field);
    EXPECT_LE(std::fabs(team.theta), std::numbers::pi_v<float>);
    const Pose2 back = red.pose(team);
    EXPECT_FLOAT_EQ(back.x, field.x);
    EXPECT_FLOAT_EQ(back.y, field.y);
    EXPECT_NEAR(back.theta, theta, 1e-6F);
  }
}

}  // namespace
}  // namespace trot
