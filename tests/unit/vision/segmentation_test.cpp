#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>

#include "trot/util/rng.hpp"
#include "trot/vision/segmentation.hpp"
#include "vision_test_support.hpp"

namespace trot::vision {
namespace {
using testing::TestImage;

// area, bbox, twice the sum of x, sum of y, colour
using BlobKey = std::tuple<int, int, int, int, int, int, long long, long long>;

// 4-connected flood fill per colour over the classified masks: the reference.
std::vector<BlobKey> floodFillBlobs(const TestImage& image, const ColorTable& table, int firstRow) {
  const int w = image.width;
  const int h = image.height;
  std::vector<ColorMask> masks(static_cast<std::size_t>(w * h));
  classifyImage(image.data(), w, h, table, masks.data());
  std::vector<BlobKey> blobs;
  std::vector<int> stack;
  for (int c = 1; c <= static_cast<int>(kSymbolicColorCount); ++c) {
    const ColorMask bit = colorBit(static_cast<SymbolicColor>(c));
    std::vector<char> seen(masks.size(), 0);
    for (int start = firstRow * w; start < w * h; ++start) {
      if (seen[static_cast<std::size_t>(start)] || (masks[static_cast<std::size_t>(start)] & bit) == 0) continue;
      int area = 0, x0 = w, y0 = h, x1 = -1, y1 = -1;
      long long sx = 0, sy = 0;
      stack.assign(1, start);
      seen[static_cast<std::size_t>(start)] = 1;
      while (!stack.empty()) {
        const int p = stack.back();
        stack.pop_back();
        const int x = p % w;
        const int y = p / w;
        ++area;
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
        sx += 2 * x;
        sy += y;
        const int nx[4] = {x - 1, x + 1, x, x};
        const int ny[4] = {y, y, y - 1, y + 1};
        for (int k = 0; k < 4; ++k) {
          if (nx[k] < 0 || nx[k] >= w || ny[k] < firstRow || ny[k] >= h) continue;
          const int q = ny[k] * w + nx[k];
          if (seen[static_cast<std::size_t>(q)] || (masks[static_cast<std::size_t>(q)] & bit) == 0) continue;
          seen[static_cast<std::size_t>(q)] = 1;
          stack.push_back(q);
        }
      }
      blobs.emplace_back(c, area, x0, y0, x1, y1, sx, sy);
    }
  }
  std::sort(blobs.begin(), blobs.end());
  return blobs;
}

std::vector<BlobKey> segmenterBlobs(const Segmenter& s) {
  std::vector<BlobKey> blobs;
  for (std::size_t i = 0; i < s.blobCount(); ++i) {
    const Blob& b = s.blob(i);
    blobs.emplace_back(static_cast<int>(b.color), b.area, b.x0, b.y0, b.x1, b.y1,
                       std::llround(static_cast<double>(b.cx) * 2.0 * b.area), std::llround(static_cast<double>(b.cy) * b.area));
  }
  std::sort(blobs.begin(), blobs.end());
  return blobs;
}

TestImage randomImage(Rng& rng, int w, int h) {
  TestImage image(w, h);
  const std::uint8_t levels[] = {testing::levelOf(SymbolicColor::None), testing::levelOf(SymbolicColor::Green),
                                 testing::levelOf(SymbolicColor::Orange), testing::levelOf(SymbolicColor::Red),
                                 testing::levelOf(SymbolicColor::White), testing::kOrangeRedLevel};
  // Rectangles give large blobs, speckle gives many small ones and ragged edges.
  for (int k = 0; k < 30; ++k) {
    const int x0 = static_cast<int>(rng.below(static_cast<std::uint64_t>(w)));
    const int y0 = static_cast<int>(rng.below(static_cast<std::uint64_t>(h)));
    const int x1 = std::min(w - 1, x0 + static_cast<int>(rng.below(40)));
    const int y1 = std::min(h - 1, y0 + static_cast<int>(rng.below(40)));
    const std::uint8_t level = levels[rng.below(6)];
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) image.setLevel(x, y, level);
  }
  for (int k = 0; k < w * h / 6; ++k)
    image.setLevel(static_cast<int>(rng.below(static_cast<std::uint64_t>(w))),
                   static_cast<int>(rng.below(static_cast<std::uint64_t>(h))), levels[rng.below(6)]);
  return image;
}

TEST(Segmentation, MatchesFloodFillOnRandomImages) {
  const ColorTable table = testing::paletteTable();
  SegmenterLimits limits;
  limits.minListedArea = 1;
  Segmenter segmenter(limits);
  Rng rng(42);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 2 * (4 + static_cast<int>(rng.below(60)));
    const int h = 3 + static_cast<int>(rng.below(90));
    const TestImage image = randomImage(rng, w, h);
    const int firstRow = trial % 4 == 0 ? static_cast<int>(rng.below(static_cast<std::uint64_t>(h))) : 0;
    ASSERT_TRUE(segmenter.segment(image.data(), w, h, table, firstRow));
    ASSERT_EQ(segmenter.overflows(), 0U);
    const auto expected = floodFillBlobs(image, table, firstRow);
    ASSERT_EQ(segmenterBlobs(segmenter), expected) << "trial " << trial << " " << w << "x" << h;
  }
}

TEST(Segmentation, MultiLabelPixelsJoinABlobOfEachColour) {
  TestImage image(16, 4, SymbolicColor::None);
  image.rect(0, 0, 3, 3, SymbolicColor::Orange);
  image.rect(4, 0, 5, 3, SymbolicColor::None);
  for (int y = 0; y < 4; ++y)
    for (int x = 4; x < 6; ++x) image.setLevel(x, y, testing::kOrangeRedLevel);
  image.rect(6, 0, 9, 3, SymbolicColor::Red);
  Segmenter segmenter;
  ASSERT_TRUE(segmenter.segment(image.data(), 16, 4, testing::paletteTable()));
  ASSERT_EQ(segmenter.colorBlobCount(SymbolicColor::Orange), 1U);
  ASSERT_EQ(segmenter.colorBlobCount(SymbolicColor::Red), 1U);
  EXPECT_EQ(segmenter.colorBlob(SymbolicColor::Orange, 0).area, 24);  // orange + shade
  EXPECT_EQ(segmenter.colorBlob(SymbolicColor::Orange, 0).x1, 5);
  EXPECT_EQ(segmenter.colorBlob(SymbolicColor::Red, 0).area, 24);  // shade + red
  EXPECT_EQ(segmenter.colorBlob(SymbolicColor::Red, 0).x0, 4);
}

TEST(Segmentation, StatisticsAndEdgeContact) {
  TestImage image(40, 30, SymbolicColor::Green);
  image.rect(10, 5, 19, 9, SymbolicColor::Orange);   // inside
  image.rect(30, 20, 39, 29, SymbolicColor::Yellow);  // bottom-right corner
  Segmenter segmenter;
  ASSERT_TRUE(segmenter.segment(image.data(), 40, 30, testing::paletteTable()));
  const Blob& ball = segmenter.colorBlob(SymbolicColor::Orange, 0);
  EXPECT_EQ(ball.area, 50);
  EXPECT_FLOAT_EQ(ball.cx, 14.5F);
  EXPECT_FLOAT_EQ(ball.cy, 7.0F);
  EXPECT_FALSE(ball.touchesEdge());
  const Blob& corner = segmenter.colorBlob(SymbolicColor::Yellow, 0);
  EXPECT_TRUE(corner.touchesRight);
  EXPECT_TRUE(corner.touchesBottom);
  EXPECT_FALSE(corner.touchesLeft);
  EXPECT_FALSE(corner.touchesTop);
  const Blob& field = segmenter.colorBlob(SymbolicColor::Green, 0);
  EXPECT_EQ(field.area, 40 * 30 - 50 - 100);
  EXPECT_TRUE(field.touchesLeft && field.touchesTop);
}

TEST(Segmentation, RefusesFramesBeyondItsLimitsAndCountsOverflow) {
  SegmenterLimits limits;
  limits.maxWidth = 32;
  limits.maxHeight = 32;
  limits.maxRuns = 10;
  Segmenter segmenter(limits);
  TestImage big(34, 10);
  EXPECT_FALSE(segmenter.segment(big.data(), 34, 10, testing::paletteTable()));
  EXPECT_FALSE(segmenter.segment(big.data(), 31, 10, testing::paletteTable()));  // odd width is not YUYV
  TestImage stripes(32, 32, SymbolicColor::None);
  for (int x = 0; x < 32; x += 2) stripes.rect(x, 0, x, 31, SymbolicColor::Green);
  EXPECT_TRUE(segmenter.segment(stripes.data(), 32, 32, testing::paletteTable()));
  EXPECT_EQ(segmenter.runCount(), 10U);
  EXPECT_EQ(segmenter.overflows(), 1U);
}

}  // namespace
}  // namespace trot::vision
