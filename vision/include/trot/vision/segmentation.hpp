#pragma once
// Per-frame colour segmentation the CMVision way: classify each pixel through the colour table,
// run-length encode each row, merge vertically overlapping runs of the same colour with
// union-find (4-connected), then collect blob statistics. Because a table cell may hold several
// colours, a pixel belongs to one blob of each of its colours: the shade of the ball is in the
// orange ball blob and in a red blob at once.
//
// Every buffer is sized in the constructor for the largest frame, so segment() never allocates.
#include <array>
#include <cstdint>
#include <vector>

#include "trot/vision/color_table.hpp"

namespace trot::vision {

struct Run {
  std::uint16_t x0 = 0;  // first and last column, inclusive
  std::uint16_t x1 = 0;
  std::uint16_t y = 0;
  std::uint8_t color = 0;  // SymbolicColor code
  std::int32_t parent = 0;
  std::int32_t nextSameColor = -1;  // next run of this colour in the same row
  std::int32_t blob = -1;           // after segment(): the blob this run belongs to
};

struct Blob {
  SymbolicColor color = SymbolicColor::None;
  std::int32_t area = 0;  // pixels
  std::int32_t x0 = 0;    // bounding box, inclusive
  std::int32_t y0 = 0;
  std::int32_t x1 = 0;
  std::int32_t y1 = 0;
  float cx = 0.0F;  // centroid
  float cy = 0.0F;
  bool touchesLeft = false;
  bool touchesRight = false;
  bool touchesTop = false;
  bool touchesBottom = false;
  std::int32_t firstRun = 0;  // lowest run index of the blob (its union-find root)
  std::int32_t width() const { return x1 - x0 + 1; }
  std::int32_t height() const { return y1 - y0 + 1; }
  std::int32_t longerSide() const { return width() > height() ? width() : height(); }
  bool touchesEdge() const { return touchesLeft || touchesRight || touchesTop || touchesBottom; }
  float fill() const { return static_cast<float>(area) / static_cast<float>(width() * height()); }
};

struct SegmenterLimits {
  int maxWidth = 640;
  int maxHeight = 480;
  std::size_t maxRuns = 640 * 480;
  std::size_t maxBlobs = 8192;
  // Blobs smaller than this are counted but left out of the per-colour lists.
  std::int32_t minListedArea = 3;
};

// Writes one colour mask per pixel (the memory-limit reference pass, and the label image of
// `trot detect`).
void classifyImage(const std::uint8_t* yuyv, int width, int height, const ColorTable& table, ColorMask* out);

class Segmenter {
 public:
  explicit Segmenter(const SegmenterLimits& limits = {});

  // Segments rows [firstRow, height) of a YUYV frame (rows above firstRow are sky). Frames
  // larger than the limits are refused (returns false, no blobs).
  bool segment(const std::uint8_t* yuyv, int width, int height, const ColorTable& table, int firstRow = 0);

  const std::vector<Run>& runs() const { return runs_; }
  std::size_t runCount() const { return runCount_; }
  std::size_t blobCount() const { return blobCount_; }
  const Blob& blob(std::size_t i) const { return blobs_[i]; }
  // Listed blobs of one colour, largest first.
  std::size_t colorBlobCount(SymbolicColor c) const { return colorCount_[static_cast<std::size_t>(c)]; }
  const Blob& colorBlob(SymbolicColor c, std::size_t rank) const {
    return blobs_[static_cast<std::size_t>(
        byColor_[static_cast<std::size_t>(c)][rank])];
  }
  std::int32_t colorBlobIndex(SymbolicColor c, std::size_t rank) const {
    return byColor_[static_cast<std::size_t>(c)][rank];
  }
  // Frames whose runs or blobs did not all fit (the rest of such a frame is dropped).
  std::uint64_t overflows() const { return overflows_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int firstRow() const { return firstRow_; }

 private:
  std::int32_t find(std::int32_t i);
  void mergeRows(const std::array<std::int32_t, kSymbolicColorCount + 1>& above,
                 const std::array<std::int32_t, kSymbolicColorCount + 1>& below);
  void collectBlobs();

  SegmenterLimits limits_;
  std::vector<Run> runs_;
  std::size_t runCount_ = 0;
  std::vector<Blob> blobs_;
  std::vector<std::array<std::int64_t, 2>> sums_;  // per blob: sum of 2x, sum of y
  std::size_t blobCount_ = 0;
  std::array<std::vector<std::int32_t>, kSymbolicColorCount + 1> byColor_;
  std::array<std::size_t, kSymbolicColorCount + 1> colorCount_{};
  std::uint64_t overflows_ = 0;
  int width_ = 0;
  int height_ = 0;
  int firstRow_ = 0;
};

}  // namespace trot::vision
