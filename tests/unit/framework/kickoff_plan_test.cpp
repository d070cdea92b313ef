// The kick-off placement file (data/kickoff/*.yaml) and its checks.
#include <gtest/gtest.h>

#include <string>

#include "trot/framework/kickoff_plan.hpp"

namespace {
const trot::FieldModel& field() {
  static const trot::FieldModel f = trot::loadField(trot::defaultFieldPath());
  return f;
}

std::string validPlan() {
  return R"(format: trot-kickoff
version: 1
slots:
  - {player: 1, x: -2500, y: 0, theta: 0}
  - {player: 2, x: -1600, y: 400, theta: 0}
  - {player: 3, x: -800, y: -500, theta: 0.5}
  - {player: 4, x: -400, y: 200, theta: 0}
kicking:
  - {player: 4, x: -300, y: 0, theta: 0}
)";
}

std::string errorOf(const std::string& text) {
  try {
    trot::parseKickoffPlan(text, "plan.yaml", field());
  } catch (const trot::KickoffError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) return "(pattern not in the plan: " + from + ")";
  return text.replace(at, from.size(), to);
}
}  // namespace

TEST(KickoffPlan, DefaultFileHasEveryPlayerInTheOwnHalf) {
  const trot::KickoffPlan plan = trot::loadKickoffPlan(trot::defaultKickoffPath(), field());
  for (int player = 1; player <= 4; ++player) {
    for (bool kicking : {false, true}) {
      const trot::Pose2 s = plan.slot(player, kicking);
      EXPECT_LE(s.x, 0.0F) << player;
      EXPECT_GE(s.x, -field().halfLength()) << player;
      EXPECT_LE(std::abs(s.y), field().halfWidth()) << player;
    }
  }
  // The goalie stands on its goal's centre line; the kicking team's player 4 at the centre circle.
  EXPECT_NEAR(plan.slot(1, false).x, -0.93F * field().halfLength(), 1.0F);
  EXPECT_FLOAT_EQ(plan.slot(1, false).y, 0.0F);
  EXPECT_NEAR(plan.slot(4, true).x, -(field().centerCircleDiameter / 2.0F + 150.0F), 1.0F);
  EXPECT_FLOAT_EQ(plan.slot(4, true).y, 0.0F);
  EXPECT_NE(plan.slot(4, false).x, plan.slot(4, true).x);
  EXPECT_FLOAT_EQ(plan.slot(2, true).x, plan.slot(2, false).x);  // no kicking entry: the slot
}

TEST(KickoffPlan, ParsesSlotsAndKickingOverrides) {
  const trot::KickoffPlan plan = trot::parseKickoffPlan(validPlan(), "plan.yaml", field());
  EXPECT_FLOAT_EQ(plan.slot(3, false).x, -800.0F);
  EXPECT_FLOAT_EQ(plan.slot(3, false).y, -500.0F);
  EXPECT_FLOAT_EQ(plan.slot(3, false).theta, 0.5F);
  EXPECT_FLOAT_EQ(plan.slot(4, false).x, -400.0F);
  EXPECT_FLOAT_EQ(plan.slot(4, true).x, -300.0F);
  EXPECT_FLOAT_EQ(plan.slot(9, false).x, -400.0F);  // clamped to the last player
}

TEST(KickoffPlan, ErrorsNameFileLineKeyAndRange) {
  EXPECT_EQ(errorOf(validPlan()), "");
  // The other half: x must be in [-2700, 0]; line 6 is player 3's slot.
  EXPECT_EQ(errorOf(replaced(validPlan(), "x: -800", "x: 800")),
            "plan.yaml:6: key 'slots[2].x': value 800 out of range; allowed: [-2700, 0]");
  EXPECT_EQ(errorOf(replaced(validPlan(), "y: 400", "y: 1900")),
            "plan.yaml:5: key 'slots[1].y': value 1900 out of range; allowed: [-1800, 1800]");
  EXPECT_EQ(errorOf(replaced(validPlan(), "theta: 0.5", "theta: left")),
            "plan.yaml:6: key 'slots[2].theta': not a number; allowed: number in [-3.14159, 3.14159]");
  EXPECT_EQ(errorOf(replaced(validPlan(), "player: 3", "player: 2")),
            "plan.yaml:6: key 'slots[2].player': player 2 given twice");
  EXPECT_EQ(errorOf(replaced(validPlan(), "player: 3", "player: 2.5")),
            "plan.yaml:6: key 'slots[2].player': not a whole number; allowed: 1 to 4");
  EXPECT_EQ(errorOf(replaced(validPlan(), "  - {player: 4, x: -400, y: 200, theta: 0}\n", "")),
            "plan.yaml:4: key 'slots': no slot for player 4; every player 1 to 4 needs one");
  EXPECT_EQ(errorOf(replaced(validPlan(), "theta: 0.5}", "theta: 0.5, z: 3}")),
            "plan.yaml:6: key 'slots[2].z': unknown key; allowed: player, x, y, theta");
  EXPECT_EQ(errorOf(replaced(validPlan(), "x: -400, y: 200", "x: -100, y: 50")),
            "plan.yaml:7: key 'slots[3]': inside the centre circle (radius 180 mm); only a kicking slot may be there");
  EXPECT_EQ(errorOf(replaced(validPlan(), "{player: 4, x: -300", "{player: 4, x: -100")), "");  // kicking may
  EXPECT_EQ(errorOf(replaced(validPlan(), "version: 1", "version: 2")),
            "plan.yaml:2: key 'version': value 2 out of range; allowed: [1, 1]");
  EXPECT_EQ(errorOf(replaced(validPlan(), "trot-kickoff", "trot-field")), "plan.yaml:1: key 'format': must be 'trot-kickoff'");
  EXPECT_EQ(errorOf(replaced(validPlan(), "slots:", "slot:")).rfind("plan.yaml:3: key 'slot': unknown key", 0), 0U);
  EXPECT_NE(errorOf("slots: [").find("plan.yaml:"), std::string::npos);
  EXPECT_THROW(trot::loadKickoffPlan("/nonexistent/kickoff.yaml", field()), trot::KickoffError);
}
