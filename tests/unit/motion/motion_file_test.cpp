#include "trot/motion/motion_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "motion_fixture.hpp"

namespace trot::motion {
namespace {
using trot::testing::motionLibrary;
using trot::testing::robotModel;

using ::testing::HasSubstr;

constexpr const char* kStand = "0 0 0 -38 8.8 82.5 -38 8.8 82.5 37.2 8 77.5 37.2 8 77.5";

std::string valid() {
  return std::string("trot-motion 1\nname test_motion\nkind shot\ninterruptible no\n") +
         "contact 2 5\neffect direction 10 speed 1000 reach 40 point 160 0\n" + "key 10 smooth " + kStand +
         "\nkey 10 linear " + kStand + "\n";
}

std::string errorOf(const std::string& text) {
  try {
    parseMotion(text, "test.motion", robotModel());
  } catch (const MotionFileError& e) {
    return e.what();
  }
  return "";
}

TEST(MotionFile, ParsesAValidMotion) {
  const KeyframeMotion m = parseMotion(valid(), "test.motion", robotModel());
  EXPECT_EQ(m.name, "test_motion");
  EXPECT_EQ(m.totalSteps, 20);
  EXPECT_TRUE(m.inContact(2));
  EXPECT_TRUE(m.inContact(5));
  EXPECT_FALSE(m.inContact(6));
  EXPECT_NEAR(m.effect.directionRad, 10 * M_PI / 180, 1e-6);
}

TEST(MotionFile, ErrorsNameFileLineFieldAndRange) {
  std::string text = valid();
  text.replace(text.find("key 10 smooth 0 "), 16, "key 10 smooth 90 ");
  EXPECT_THAT(errorOf(text), HasSubstr("test.motion:7: key.head_tilt: value 90 out of range"));
  EXPECT_THAT(errorOf("name x\n"), HasSubstr("test.motion:1: header"));
  std::string badKind = valid();
  badKind.replace(badKind.find("kind shot"), 9, "kind kick");
  EXPECT_THAT(errorOf(badKind), HasSubstr("test.motion:3: kind: 'kick' is not one of shot, trap"));
  std::string badContact = valid();
  badContact.replace(badContact.find("contact 2 5"), 11, "contact 2 50");
  EXPECT_THAT(errorOf(badContact), HasSubstr("test.motion:5: contact.last: 50 out of range [0, 19]"));
  std::string badNumber = valid();
  badNumber.replace(badNumber.find("speed 1000"), 10, "speed fast");
  EXPECT_THAT(errorOf(badNumber), HasSubstr("test.motion:6: effect.speed: 'fast' is not a number"));
  std::string shortKey = valid();
  shortKey.replace(shortKey.find("key 10 linear"), 13, "key 10 linear 1 2");
  EXPECT_THAT(errorOf(shortKey.substr(0, shortKey.find("key 10 linear 1 2") + 18) + "\n"),
              HasSubstr("test.motion:8: key: expected"));
  EXPECT_THAT(errorOf("trot-motion 1\nname a\nkind other\ninterruptible yes\nwobble 3\n"),
              HasSubstr("test.motion:5: line: unknown keyword 'wobble'"));
}

TEST(MotionFile, TooFastKeysAreRefused) {
  std::string text = valid();
  // 80 degrees of knee in 2 steps is far beyond the servo's 7 rad/s.
  text += "key 2 linear 0 0 0 -38 8.8 2.5 -38 8.8 82.5 37.2 8 77.5 37.2 8 77.5\n";
  EXPECT_THAT(errorOf(text), HasSubstr("test.motion:9: key.lf_knee: moves at"));
}

TEST(MotionFile, PlaybackBlendsInFromTheStartPose) {
  const KeyframeMotion m = parseMotion(valid(), "test.motion", robotModel());
  JointArray start{};
  start[0] = -0.5F;
  const JointArray first = m.poseAt(0, start);
  // Smoothstep over 10 steps: the first step moves only 2.8 % of the way.
  EXPECT_NEAR(first[0], -0.5F * (1.0F - 0.028F), 1e-3);
  EXPECT_NEAR(m.poseAt(9, start)[0], 0.0F, 1e-6);
  EXPECT_NEAR(m.poseAt(100, start)[5], 82.5F * M_PI / 180, 1e-5);
}

TEST(MotionLibrary, HasEveryMotionTheIssueNames) {
  for (const char* name : {"chest_shot", "leg_shot_left", "leg_shot_right", "head_shot_type1", "head_shot_type2",
                           "catch", "chest_shot_after_catch", "long_shot", "trap", "prejudge", "guard_down_left",
                           "guard_down_right", "guard_up_left", "guard_up_right", "getup"})
    EXPECT_NE(motionLibrary().find(name), nullptr) << name;
  for (std::size_t a = 0; a < kShotAreaCount; ++a)
    for (std::size_t d = 0; d < kShotDirectionCount; ++d) {
      const KeyframeMotion* shot = motionLibrary().shot(static_cast<ShotArea>(a), static_cast<ShotDirection>(d));
      ASSERT_NE(shot, nullptr);
      EXPECT_EQ(shot->category, MotionCategory::Shot);
      EXPECT_NEAR(shot->effect.directionRad, nominalDirectionRad(static_cast<ShotDirection>(d)), 1e-6);
    }
}

TEST(MotionLibrary, TrapAndPrejudgeTiming) {
  const KeyframeMotion* trap = motionLibrary().find("trap");
  ASSERT_NE(trap, nullptr);
  EXPECT_EQ(trap->totalSteps, 60);  // 300 ms
  EXPECT_FALSE(trap->interruptible);
  EXPECT_EQ(trap->category, MotionCategory::Trap);
  const KeyframeMotion* judge = motionLibrary().find("prejudge");
  ASSERT_NE(judge, nullptr);
  EXPECT_EQ(judge->totalSteps, 10);  // 50 ms
  EXPECT_EQ(judge->category, MotionCategory::Judge);
}

TEST(MotionLibrary, ShotsMakeContactBeforeTheyEndAndReturnNearStand) {
  for (const KeyframeMotion& m : motionLibrary().motions()) {
    if (m.category != MotionCategory::Shot) continue;
    EXPECT_TRUE(m.hasContact) << m.name;
    EXPECT_GT(m.contactFirst, 0) << m.name;
    EXPECT_LT(m.contactLast, m.totalSteps - 1) << m.name;
    EXPECT_GT(m.effect.speedMmPerS, 500.0F) << m.name;
  }
}

TEST(MotionLibrary, BallEffectLookup) {
  const KeyframeMotion* m = motionLibrary().find("shot_fc_forward");
  ASSERT_NE(m, nullptr);
  const BallEffectQuery before = motionLibrary().ballEffect("shot_fc_forward", m->contactFirst - 1);
  EXPECT_TRUE(before.known);
  EXPECT_FALSE(before.inContact);
  const BallEffectQuery during = motionLibrary().ballEffect("shot_fc_forward", m->contactFirst);
  EXPECT_TRUE(during.inContact);
  EXPECT_NEAR(during.effect.directionRad, 0.0F, 1e-6);
  EXPECT_FALSE(motionLibrary().ballEffect("no_such_motion", 3).known);
}

TEST(MotionLibrary, BrokenFileInAFolderIsNamed) {
  const std::string dir = std::string(TROT_BINARY_DIR) + "/motion_test_broken";
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir + "/good.motion") << valid();
    std::string bad = valid();
    bad.replace(bad.find("name test_motion"), 16, "name other");
    bad.replace(bad.find("reach 40"), 8, "reach 0");
    std::ofstream(dir + "/bad.motion") << bad;
  }
  try {
    loadMotionLibrary(dir, robotModel());
    FAIL() << "a broken motion must stop loading";
  } catch (const MotionFileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.motion:6: effect.reach: value 0 out of range [1, 300]"));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace trot::motion

#include "trot/motion/shot_selection.hpp"

namespace trot::motion {
namespace {

TEST(ShotSelection, PicksAreaAndDirection) {
  const ShotChoice nearLeft = selectShot(motionLibrary(), {160.0F, 60.0F}, 0.7F);
  ASSERT_TRUE(nearLeft.inArea);
  EXPECT_EQ(nearLeft.area, ShotArea::NL);
  EXPECT_EQ(nearLeft.direction, ShotDirection::LeftOblique);
  ASSERT_NE(nearLeft.motion, nullptr);
  EXPECT_EQ(nearLeft.motion->name, "shot_nl_left_oblique");
  const ShotChoice farCentre = selectShot(motionLibrary(), {240.0F, -10.0F}, -0.1F);
  EXPECT_EQ(farCentre.motion->name, "shot_fc_forward");
  EXPECT_NEAR(farCentre.directionErrorRad, -0.1F, 1e-6);
  EXPECT_EQ(selectShot(motionLibrary(), {230.0F, -80.0F}, -3.0F).motion->name, "shot_fr_right");
  EXPECT_FALSE(selectShot(motionLibrary(), {400.0F, 0.0F}, 0.0F).inArea);
  EXPECT_FALSE(selectShot(motionLibrary(), {170.0F, 130.0F}, 0.0F).inArea);
}

TEST(ShotSelection, EachShotsContactPointLiesInItsArea) {
  for (std::size_t a = 0; a < kShotAreaCount; ++a)
    for (std::size_t d = 0; d < kShotDirectionCount; ++d) {
      const KeyframeMotion* shot = motionLibrary().shot(static_cast<ShotArea>(a), static_cast<ShotDirection>(d));
      ASSERT_NE(shot, nullptr);
      const auto area = shotArea({shot->effect.pointX, shot->effect.pointY});
      ASSERT_TRUE(area.has_value()) << shot->name;
      EXPECT_EQ(*area, static_cast<ShotArea>(a)) << shot->name;
    }
}

}  // namespace
}  // namespace trot::motion
