// The choice between the normal and the dim colour table by the image's mean luma: hysteresis
// between the two thresholds, a streak of frames before a change, and refused settings.
#include "trot/vision/table_switch.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace trot::vision {
namespace {

TEST(LightTableSwitch, GoesDimAndBackOnlyBeyondTheThresholds) {
  LightTableSwitch s({.dimBelow = 60.0F, .normalAbove = 75.0F, .frames = 1});
  EXPECT_FALSE(s.update(90.0F));
  EXPECT_FALSE(s.update(61.0F));  // between the thresholds: stays on the normal table
  EXPECT_TRUE(s.update(59.0F));
  EXPECT_TRUE(s.update(70.0F));  // between: stays dim
  EXPECT_TRUE(s.update(75.0F));  // not over
  EXPECT_FALSE(s.update(76.0F));
  EXPECT_EQ(s.switches(), 2U);
}

TEST(LightTableSwitch, OneOddFrameDoesNotFlipTheTable) {
  LightTableSwitch s({.dimBelow = 60.0F, .normalAbove = 75.0F, .frames = 3});
  // A bright scene with single dark frames (the camera looking at the hall) keeps the normal table.
  for (int i = 0; i < 30; ++i) EXPECT_FALSE(s.update(i % 3 == 0 ? 40.0F : 90.0F)) << i;
  EXPECT_EQ(s.switches(), 0U);
  EXPECT_FALSE(s.update(40.0F));
  EXPECT_FALSE(s.update(40.0F));
  EXPECT_TRUE(s.update(40.0F));  // the third dark frame in a row
  // A luma that flickers around one threshold does not flicker the table.
  for (int i = 0; i < 30; ++i) EXPECT_TRUE(s.update(i % 2 == 0 ? 58.0F : 66.0F)) << i;
  EXPECT_EQ(s.switches(), 1U);
  s.reset();
  EXPECT_FALSE(s.dim());
  EXPECT_EQ(s.switches(), 0U);
}

TEST(LightTableSwitch, RefusesSettingsWithoutAGap) {
  EXPECT_THROW(LightTableSwitch({.dimBelow = 70.0F, .normalAbove = 70.0F, .frames = 1}), std::invalid_argument);
  EXPECT_THROW(LightTableSwitch({.dimBelow = 80.0F, .normalAbove = 70.0F, .frames = 1}), std::invalid_argument);
  EXPECT_THROW(LightTableSwitch({.dimBelow = -1.0F, .normalAbove = 70.0F, .frames = 1}), std::invalid_argument);
  EXPECT_THROW(LightTableSwitch({.dimBelow = 60.0F, .normalAbove = 256.0F, .frames = 1}), std::invalid_argument);
  EXPECT_THROW(LightTableSwitch({.dimBelow = 60.0F, .normalAbove = 70.0F, .frames = 0}), std::invalid_argument);
}

}  // namespace
}  // namespace trot::vision
