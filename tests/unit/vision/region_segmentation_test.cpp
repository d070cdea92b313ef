#include "trot/vision/region_segmentation.hpp"

#include <gtest/gtest.h>

#include "trot/util/rng.hpp"

namespace trot::vision {
namespace {

TEST(RegionSegmentation, NoisyHalvesBecomeTwoRegions) {
  const int w = 40, h = 20;
  std::vector<std::uint8_t> yuv(static_cast<std::size_t>(w * h * 3));
  Rng rng(3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool left = x < 20;
      auto* p = &yuv[static_cast<std::size_t>((y * w + x) * 3)];
      p[0] = static_cast<std::uint8_t>((left ? 80 : 200) + static_cast<int>(rng.below(5)));
      p[1] = static_cast<std::uint8_t>((left ? 100 : 150) + static_cast<int>(rng.below(3)));
      p[2] = 128;
    }
  std::vector<std::int32_t> regionOf;
  EXPECT_EQ(segmentRegions(yuv.data(), w, h, RegionParameters{}, regionOf), 2);
  EXPECT_EQ(regionOf[0], 0);
  EXPECT_EQ(regionOf[static_cast<std::size_t>(w - 1)], 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) EXPECT_EQ(regionOf[static_cast<std::size_t>(y * w + x)], x < 20 ? 0 : 1);
}

TEST(RegionSegmentation, ColourMergingJoinsCloseNeighbours) {
  // Three stripes: the middle differs from the left by a step over the pixel threshold but
  // within the region threshold, so colour merging joins them; the right stays apart.
  const int w = 30, h = 4;
  std::vector<std::uint8_t> yuv(static_cast<std::size_t>(w * h * 3), 128);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) yuv[static_cast<std::size_t>((y * w + x) * 3)] = x < 10 ? 100 : x < 20 ? 118 : 200;
  std::vector<std::int32_t> regionOf;
  RegionParameters p;
  p.pixelThreshold = 10;
  p.regionThreshold = 20;
  EXPECT_EQ(segmentRegions(yuv.data(), w, h, p, regionOf), 2);
  EXPECT_EQ(regionOf[5], regionOf[15]);
  EXPECT_NE(regionOf[15], regionOf[25]);
  p.regionThreshold = 10;
  EXPECT_EQ(segmentRegions(yuv.data(), w, h, p, regionOf), 3);
}

}  // namespace
}  // namespace trot::vision

#include "trot/vision/color_learning.hpp"

namespace trot::vision {
namespace {
TEST(ColorLearning, NearestNeighbourWithinRadiusAndMultiLabel) {
  ColorSamples samples;
  samples.add(100, 100, 100, SymbolicColor::Orange, 5);  // cell (25, 25, 25)
  samples.add(100, 100, 112, SymbolicColor::Red, 5);     // cell (25, 25, 28)
  LearningParameters p;
  p.radius = 4;
  p.multiLabelMargin = 0.5F;
  const ColorTable t = learnColorTable(samples, p);
  EXPECT_EQ(t.cell(ColorTable::cellIndex(25, 25, 25)), colorBit(SymbolicColor::Orange));
  EXPECT_EQ(t.cell(ColorTable::cellIndex(25, 25, 28)), colorBit(SymbolicColor::Red));
  // Half-way between (v = 26.5 has no cell; 26 and 27 are 1 and 2 cells apart): 26 is orange
  // only; with a margin of 1 cell it is both.
  EXPECT_EQ(t.cell(ColorTable::cellIndex(25, 25, 26)), colorBit(SymbolicColor::Orange));
  p.multiLabelMargin = 1.0F;
  const ColorTable both = learnColorTable(samples, p);
  EXPECT_EQ(both.cell(ColorTable::cellIndex(25, 25, 26)),
            colorBit(SymbolicColor::Orange) | colorBit(SymbolicColor::Red));
  // Beyond the radius nothing is learnt.
  EXPECT_EQ(t.cell(ColorTable::cellIndex(25, 25, 20)), 0);
  EXPECT_NE(t.cell(ColorTable::cellIndex(25, 25, 21)), 0);
  EXPECT_EQ(samples.total(SymbolicColor::Orange), 5U);
}

TEST(ColorLearning, BackgroundSamplesKeepCellsEmpty) {
  ColorSamples samples;
  const std::uint8_t yuv[] = {100, 100, 100, 100, 100, 116};
  const std::uint8_t labels[] = {static_cast<std::uint8_t>(SymbolicColor::Orange), 0};
  samples.addImage(yuv, labels, 2, true);
  const ColorTable t = learnColorTable(samples, LearningParameters{});
  EXPECT_EQ(t.cell(ColorTable::cellIndex(25, 25, 25)), colorBit(SymbolicColor::Orange));
  EXPECT_EQ(t.cell(ColorTable::cellIndex(25, 25, 29)), 0);  // the background's own cell
  EXPECT_EQ(t.cell(ColorTable::cellIndex(25, 25, 28)), 0);  // nearer the background
  ColorScore score;
  score.addImage(t, yuv, labels, 2);
  EXPECT_DOUBLE_EQ(score.accuracy(), 1.0);
}

// The bright hall (background) and the darkest white share table cells; were a tie at distance
// zero to go to white, the hall behind a ball would read as "white around it" (a uniform) and half
// the balls under bright light would be lost. A sampled cell belongs to its majority.
TEST(ColorLearning, ACellSampledAsBothGoesToTheMajority) {
  ColorSamples samples;
  samples.add(150, 128, 128, SymbolicColor::White, 3);   // cell (37, 32, 32): a few dark whites
  samples.add(220, 128, 128, SymbolicColor::White, 50);  // cell (55, 32, 32): white proper
  samples.add(100, 100, 100, SymbolicColor::Orange, 5);  // cell (25, 25, 25)
  const std::uint8_t hall[] = {150, 129, 129};
  const std::uint8_t none[] = {0};
  for (int i = 0; i < 40; ++i) samples.addImage(hall, none, 1, true);  // same cell, 40 times background
  const std::uint8_t dimOrange[] = {101, 101, 101};
  for (int i = 0; i < 2; ++i) samples.addImage(dimOrange, none, 1, true);  // minority background
  const ColorTable t = learnColorTable(samples, LearningParameters{});
  EXPECT_EQ(t.cell(ColorTable::cellIndex(37, 32, 32)), 0);  // the hall's cell is background
  EXPECT_EQ(t.cell(ColorTable::cellIndex(38, 32, 32)), 0);  // and so are its neighbours
  EXPECT_EQ(t.cell(ColorTable::cellIndex(55, 32, 32)), colorBit(SymbolicColor::White));
  EXPECT_EQ(t.cell(ColorTable::cellIndex(25, 25, 25)), colorBit(SymbolicColor::Orange));  // colours outnumber it
  EXPECT_EQ(t.cell(ColorTable::cellIndex(25, 25, 26)), colorBit(SymbolicColor::Orange));
}
}  // namespace
}  // namespace trot::vision
