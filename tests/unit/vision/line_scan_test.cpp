// The field-line scan reads the scan columns' colours from the segmenter's runs; it must find
// exactly the points a scan that looks every pixel up in the table finds (the reference below),
// on random images of green, white, white-and-green cells and unclassified pixels, at several
// image sizes and camera pitches, including frames whose points fill the percept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "trot/util/rng.hpp"
#include "trot/vision/camera_model.hpp"
#include "trot/vision/recognition.hpp"
#include "trot/vision/segmentation.hpp"
#include "vision_test_support.hpp"

namespace trot::vision {
namespace {
constexpr std::uint8_t kWhiteGreenLevel = 250;

// The scan as it reads the table: every scan column from the horizon down, a white run between
// green (gaps of up to two pixels) projected on the ground at its middle.
std::vector<Vec2> referenceLinePoints(const std::vector<ColorMask>& masks, int width, int height, int firstRow,
                                      const CameraModel& camera, const RecognitionParameters& p, std::size_t cap) {
  std::vector<Vec2> points;
  const float scale = static_cast<float>(width) / p.referenceWidthPx;
  const int spacing = std::max(2, static_cast<int>(std::lround(p.lineScanSpacingPx * scale)));
  const int maxLinePx = std::max(2, height / 4);
  for (int x = spacing / 2; x < width && points.size() < cap; x += spacing) {
    const float horizon = camera.horizonRow(static_cast<float>(x));
    int y =
        std::max(firstRow, horizon < 0.0F ? 0 : static_cast<int>(std::min(horizon + 1.0F, static_cast<float>(height))));
    int lastGreen = -1000, whiteStart = -1, whiteEnd = -1, greenBeforeWhite = -1000;
    for (; y < height; ++y) {
      const ColorMask m =
          masks[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
      const bool white = hasColor(m, SymbolicColor::White);
      const bool green = hasColor(m, SymbolicColor::Green);
      if (white && !green) {
        if (whiteStart < 0) {
          whiteStart = y;
          greenBeforeWhite = lastGreen;
        }
        whiteEnd = y;
      } else if (green) {
        if (whiteStart >= 0 && whiteStart - greenBeforeWhite <= 3 && y - whiteEnd <= 3 &&
            whiteEnd - whiteStart + 1 <= maxLinePx) {
          Vec2 point;
          const float middle = static_cast<float>(whiteStart + whiteEnd) / 2.0F;
          if (camera.intersectPlane(static_cast<float>(x), middle, 0.0F, point) &&
              std::hypot(point.x, point.y) <= p.lineMaxRangeMm) {
            if (points.size() == cap) return points;
            points.push_back(point);
          }
        }
        whiteStart = -1;
        lastGreen = y;
      } else if (whiteStart >= 0 && y - whiteEnd > 2) {
        whiteStart = -1;
      }
    }
  }
  return points;
}

// Horizontal bands of green with white stripes, one to four pixels high, broken up by patches.
testing::TestImage randomField(Rng& rng, int w, int h) {
  testing::TestImage image(w, h, SymbolicColor::Green);
  for (int y = 0; y < h; ++y) {
    if (rng.uniform(0.0, 1.0) < 0.12) {
      const int rows = 1 + static_cast<int>(rng.uniform(0.0, 4.0));
      image.rect(0, y, w - 1, std::min(h - 1, y + rows - 1), SymbolicColor::White);
      y += rows;
    }
  }
  for (int i = 0; i < 40; ++i) {
    const int x0 = static_cast<int>(rng.uniform(0.0, w - 1.0)), y0 = static_cast<int>(rng.uniform(0.0, h - 1.0));
    const int x1 = std::min(w - 1, x0 + static_cast<int>(rng.uniform(0.0, 30.0)));
    const int y1 = std::min(h - 1, y0 + static_cast<int>(rng.uniform(0.0, 6.0)));
    const double kind = rng.uniform(0.0, 1.0);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        image.setLevel(x, y,
                       kind < 0.3   ? kWhiteGreenLevel
                       : kind < 0.6 ? testing::kNeutral
                                    : testing::levelOf(SymbolicColor::White));
  }
  return image;
}

TEST(LineScan, RunsGiveThePointsTheTableLookupsGive) {
  ColorTable table = testing::paletteTable();
  table.setCell(ColorTable::indexOf(kWhiteGreenLevel, testing::kNeutral, testing::kNeutral),
                colorBit(SymbolicColor::White) | colorBit(SymbolicColor::Green));
  const RecognitionParameters p;
  Segmenter segmenter;
  Recognizer recognizer(p);
  VisionResult result;
  Rng rng(27);
  int frames = 0, full = 0;
  std::size_t points = 0;
  for (const auto& [w, h] : {std::pair{208, 160}, std::pair{416, 320}, std::pair{640, 480}, std::pair{100, 80}})
    for (int i = 0; i < 12; ++i) {
      const float pitch = static_cast<float>(rng.uniform(-0.1, 0.6));
      const CameraModel camera(CameraIntrinsics{w, h}, cameraPoseFromAngles(250.0F, pitch, 0.0F));
      testing::TestImage image = randomField(rng, w, h);
      const int firstRow = skyLineRow(camera, p);
      ASSERT_TRUE(segmenter.segment(image.data(), w, h, table, firstRow));
      recognizer.recognize(segmenter, image.data(), table, camera, result);
      std::vector<ColorMask> masks(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
      classifyImage(image.data(), w, h, table, masks.data());
      const auto expected =
          referenceLinePoints(masks, w, h, segmenter.firstRow(), camera, p, result.linePoints.points.capacity());
      ASSERT_EQ(result.linePoints.points.size(), expected.size()) << w << "x" << h << " frame " << i;
      for (std::size_t k = 0; k < expected.size(); ++k) {
        EXPECT_EQ(result.linePoints.points[k].x, expected[k].x) << k;
        EXPECT_EQ(result.linePoints.points[k].y, expected[k].y) << k;
      }
      ++frames;
      points += expected.size();
      full += result.linePoints.points.full() ? 1 : 0;
    }
  EXPECT_EQ(frames, 48);
  EXPECT_GT(points, 200U);  // the images do have lines
  EXPECT_GT(full, 0);       // and some fill the percept, so the cut-off is compared too
}

}  // namespace
}  // namespace trot::vision
