#include <gtest/gtest.h>

#include "trot/util/rng.hpp"
#include "trot/vision/region_segmentation.hpp"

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
