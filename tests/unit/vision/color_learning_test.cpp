// Negative samples in learning (pixels painted "background", or every unlabelled pixel when the
// images are fully painted), the win ratio over the background, samples counted under other
// light factors, and the confusion table.
#include "trot/vision/color_learning.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <utility>
#include <vector>

namespace trot::vision {
namespace {
constexpr auto kOrange = static_cast<std::uint8_t>(SymbolicColor::Orange);

// An orange pixel in cell (25, 25, 25) and a hall pixel in cell (25, 25, 29), `hall` times.
ColorSamples orangeBesideHall(std::uint8_t hallLabel, bool unlabelledIsBackground, int hall = 1) {
  ColorSamples samples;
  const std::uint8_t yuv[] = {100, 100, 100, 100, 100, 116};
  const std::uint8_t labels[] = {kOrange, hallLabel};
  samples.addImage(yuv, labels, 1, unlabelledIsBackground);
  for (int i = 0; i < hall; ++i) samples.addImage(yuv + 3, labels + 1, 1, unlabelledIsBackground);
  return samples;
}

TEST(NegativeSamples, PaintedBackgroundIsAlwaysNegative) {
  const ColorTable t = learnColorTable(orangeBesideHall(kBackgroundLabel, false), LearningParameters{});
  EXPECT_EQ(t.cell(ColorTable::cellIndex(25, 25, 25)), colorBit(SymbolicColor::Orange));
  EXPECT_EQ(t.cell(ColorTable::cellIndex(25, 25, 29)), 0);
  EXPECT_EQ(t.cell(ColorTable::cellIndex(25, 25, 28)), 0);  // nearer the background than the orange
  EXPECT_EQ(t.cell(ColorTable::cellIndex(25, 25, 27)), colorBit(SymbolicColor::Orange));  // a tie goes to the colour
}

TEST(NegativeSamples, UnlabelledPixelsCountOnlyWhenAsked) {
  // Without negatives the hall's cell takes the orange of its neighbour (the defect of issue 27:
  // most of the hall got a colour); with them it stays empty.
  const ColorTable plain = learnColorTable(orangeBesideHall(0, false), LearningParameters{});
  EXPECT_EQ(plain.cell(ColorTable::cellIndex(25, 25, 29)), colorBit(SymbolicColor::Orange));
  const ColorTable negative = learnColorTable(orangeBesideHall(0, true), LearningParameters{});
  EXPECT_EQ(negative.cell(ColorTable::cellIndex(25, 25, 29)), 0);
}

TEST(NegativeSamples, AColourMustOutnumberTheBackgroundByTheRatio) {
  // One cell, 6 orange samples and 4 background ones: a plain majority is orange; at a ratio of
  // 2 the background wins the cell.
  ColorSamples samples;
  samples.add(100, 100, 100, SymbolicColor::Orange, 6);
  const std::uint8_t yuv[] = {100, 100, 100};
  const std::uint8_t label[] = {kBackgroundLabel};
  for (int i = 0; i < 4; ++i) samples.addImage(yuv, label, 1);
  LearningParameters p;
  EXPECT_EQ(learnColorTable(samples, p).cell(ColorTable::cellIndex(25, 25, 25)), colorBit(SymbolicColor::Orange));
  p.backgroundRatio = 2.0F;
  EXPECT_EQ(learnColorTable(samples, p).cell(ColorTable::cellIndex(25, 25, 25)), 0);
  p.backgroundRatio = 1.5F;  // 6 >= 1.5 * 4: orange again
  EXPECT_EQ(learnColorTable(samples, p).cell(ColorTable::cellIndex(25, 25, 25)), colorBit(SymbolicColor::Orange));
}

TEST(LightFactors, AColourSampledInOneLightAlsoCoversABrighterOne) {
  // A yellow pixel at Y 100 (U 60, V 160), a hall pixel beside it; at 1.3x the light the yellow
  // reads Y 130, U 128 - 68 * 1.3 = 40, V 128 + 32 * 1.3 = 170: cell (32, 10, 42).
  constexpr auto kYellow = static_cast<std::uint8_t>(SymbolicColor::Yellow);
  const std::uint8_t yuv[] = {100, 60, 160, 100, 120, 120};
  const std::uint8_t labels[] = {kYellow, kBackgroundLabel};
  const auto learn = [&](const std::vector<float>& factors, ColorMask colours) {
    ColorSamples samples;
    samples.setLightFactors(factors, colours);
    samples.addImage(yuv, labels, 2);
    return std::pair{learnColorTable(samples, LearningParameters{.radius = 1}), samples.total(SymbolicColor::None)};
  };
  const std::size_t bright = ColorTable::cellIndex(32, 10, 42);
  const auto [plain, plainBackground] = learn({}, 0);
  EXPECT_EQ(plain.cell(bright), 0);
  const auto [lit, litBackground] = learn({1.3F}, 0);
  EXPECT_EQ(lit.cell(bright), colorBit(SymbolicColor::Yellow));
  EXPECT_EQ(lit.cell(ColorTable::cellIndex(25, 15, 40)), colorBit(SymbolicColor::Yellow));  // its own light
  EXPECT_EQ(litBackground, plainBackground);  // background samples are not scaled
  const auto [other, otherBackground] = learn({1.3F}, colorBit(SymbolicColor::Pink));
  EXPECT_EQ(other.cell(bright), 0);  // only pink is scaled
  const auto [yellow, yellowBackground] = learn({1.3F}, colorBit(SymbolicColor::Yellow));
  EXPECT_EQ(yellow.cell(bright), colorBit(SymbolicColor::Yellow));
  ColorSamples samples;
  EXPECT_THROW(samples.setLightFactors({0.0F}), std::invalid_argument);
  EXPECT_THROW(samples.setLightFactors({4.5F}), std::invalid_argument);
}

TEST(ColorConfusionTable, RowsAreLabelsColumnsTheTablesAnswer) {
  ColorTable t;
  t.setCell(ColorTable::cellIndex(25, 25, 25), colorBit(SymbolicColor::Orange));
  t.setCell(ColorTable::cellIndex(25, 25, 29),
            static_cast<ColorMask>(colorBit(SymbolicColor::Red) | colorBit(SymbolicColor::Orange)));
  const std::uint8_t yuv[] = {100, 100, 100, 100, 100, 116, 100, 100, 116, 0, 0, 0, 100, 100, 100};
  const std::uint8_t labels[] = {kOrange, kOrange, static_cast<std::uint8_t>(SymbolicColor::Red), kOrange, 0};
  ColorConfusion c;
  c.addImage(t, yuv, labels, 5, false);
  const auto orange = static_cast<std::size_t>(SymbolicColor::Orange);
  const auto red = static_cast<std::size_t>(SymbolicColor::Red);
  EXPECT_EQ(c.counts[orange][orange], 2U);  // its own cell, and the multi-label cell holding orange
  EXPECT_EQ(c.counts[orange][0], 1U);       // a cell with no colour
  EXPECT_EQ(c.counts[red][red], 1U);
  EXPECT_EQ(c.multi[orange], 1U);
  EXPECT_EQ(c.rowTotal(0), 0U);  // unlabelled pixels skipped
  c.addImage(t, yuv, labels, 5, true);
  EXPECT_EQ(c.counts[0][orange], 1U);  // now a background pixel read as orange
  EXPECT_EQ(c.rowTotal(orange), 6U);
}
}  // namespace
}  // namespace trot::vision
