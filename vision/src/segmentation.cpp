#include "trot/vision/segmentation.hpp"

#include <algorithm>
#include <bit>

namespace trot::vision {

void classifyImage(const std::uint8_t* yuyv, int width, int height, const ColorTable& table, ColorMask* out) {
  const ColorMask* cells = table.data();
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  for (std::size_t i = 0; i < pixels; i += 2, yuyv += 4, out += 2) {
    const std::size_t uv = (static_cast<std::size_t>(yuyv[1] >> 2) << 6) | (yuyv[3] >> 2);
    out[0] = cells[(static_cast<std::size_t>(yuyv[0] >> 2) << 12) | uv];
    out[1] = cells[(static_cast<std::size_t>(yuyv[2] >> 2) << 12) | uv];
  }
}

Segmenter::Segmenter(const SegmenterLimits& limits)
    : limits_(limits), runs_(limits.maxRuns), blobs_(limits.maxBlobs), sums_(limits.maxBlobs) {
  for (auto& list : byColor_) list.resize(limits.maxBlobs);
}

std::int32_t Segmenter::find(std::int32_t i) {
  // Path halving: every other node on the way points to its grandparent.
  while (runs_[static_cast<std::size_t>(i)].parent != i) {
    Run& r = runs_[static_cast<std::size_t>(i)];
    r.parent = runs_[static_cast<std::size_t>(r.parent)].parent;
    i = r.parent;
  }
  return i;
}

void Segmenter::mergeRows(const std::array<std::int32_t, kSymbolicColorCount + 1>& above,
                          const std::array<std::int32_t, kSymbolicColorCount + 1>& below) {
  for (std::size_t c = 1; c <= kSymbolicColorCount; ++c) {
    std::int32_t a = above[c];
    std::int32_t b = below[c];
    while (a >= 0 && b >= 0) {
      const Run& ra = runs_[static_cast<std::size_t>(a)];
      const Run& rb = runs_[static_cast<std::size_t>(b)];
      if (ra.x1 >= rb.x0 && rb.x1 >= ra.x0) {
        const std::int32_t rootA = find(a);
        const std::int32_t rootB = find(b);
        // The lower index stays root, so a blob's root is its first run in scan order.
        if (rootA < rootB)
          runs_[static_cast<std::size_t>(rootB)].parent = rootA;
        else if (rootB < rootA)
          runs_[static_cast<std::size_t>(rootA)].parent = rootB;
      }
      if (ra.x1 < rb.x1)
        a = ra.nextSameColor;
      else
        b = rb.nextSameColor;
    }
  }
}

bool Segmenter::segment(const std::uint8_t* yuyv, int width, int height, const ColorTable& table, int firstRow) {
  runCount_ = 0;
  blobCount_ = 0;
  colorCount_.fill(0);
  width_ = width;
  height_ = height;
  firstRow_ = std::clamp(firstRow, 0, height > 0 ? height : 0);
  if (yuyv == nullptr || width <= 0 || height <= 0 || width > limits_.maxWidth || height > limits_.maxHeight ||
      (width & 1) != 0)
    return false;

  const ColorMask* cells = table.data();
  std::array<std::int32_t, kSymbolicColorCount + 1> above;
  std::array<std::int32_t, kSymbolicColorCount + 1> head;
  std::array<std::int32_t, kSymbolicColorCount + 1> tail;
  above.fill(-1);
  bool overflow = false;
  const std::size_t maxRuns = runs_.size();

  for (int y = firstRow_; y < height && !overflow; ++y) {
    head.fill(-1);
    tail.fill(-1);
    const auto emit = [&](int x0, int x1, ColorMask mask) {
      while (mask != 0) {
        const auto color = static_cast<std::size_t>(std::countr_zero(mask)) + 1;
        mask = static_cast<ColorMask>(mask & (mask - 1));
        // A colour that goes on while the mask changes (orange into orange-and-red) stays one run.
        if (tail[color] >= 0 && runs_[static_cast<std::size_t>(tail[color])].x1 + 1 == x0) {
          runs_[static_cast<std::size_t>(tail[color])].x1 = static_cast<std::uint16_t>(x1);
          continue;
        }
        if (runCount_ >= maxRuns) {
          overflow = true;
          return;
        }
        const auto index = static_cast<std::int32_t>(runCount_++);
        Run& r = runs_[static_cast<std::size_t>(index)];
        r.x0 = static_cast<std::uint16_t>(x0);
        r.x1 = static_cast<std::uint16_t>(x1);
        r.y = static_cast<std::uint16_t>(y);
        r.color = static_cast<std::uint8_t>(color);
        r.parent = index;
        r.nextSameColor = -1;
        r.blob = -1;
        if (tail[color] >= 0)
          runs_[static_cast<std::size_t>(tail[color])].nextSameColor = index;
        else
          head[color] = index;
        tail[color] = index;
      }
    };
    const std::uint8_t* p = yuyv + static_cast<std::size_t>(y) * static_cast<std::size_t>(width) * 2;
    ColorMask runMask = 0;
    int start = 0;
    for (int x = 0; x < width; x += 2, p += 4) {
      const std::size_t uv = (static_cast<std::size_t>(p[1] >> 2) << 6) | (p[3] >> 2);
      const ColorMask m0 = cells[(static_cast<std::size_t>(p[0] >> 2) << 12) | uv];
      const ColorMask m1 = cells[(static_cast<std::size_t>(p[2] >> 2) << 12) | uv];
      if (m0 != runMask) {
        if (runMask != 0) emit(start, x - 1, runMask);
        runMask = m0;
        start = x;
      }
      if (m1 != runMask) {
        if (runMask != 0) emit(start, x, runMask);
        runMask = m1;
        start = x + 1;
      }
    }
    if (runMask != 0) emit(start, width - 1, runMask);
    mergeRows(above, head);
    above = head;
  }
  collectBlobs();
  if (overflow) ++overflows_;
  return true;
}

void Segmenter::collectBlobs() {
  bool overflow = false;
  for (std::size_t i = 0; i < runCount_; ++i) {
    Run& r = runs_[i];
    const std::int32_t root = find(static_cast<std::int32_t>(i));
    if (root == static_cast<std::int32_t>(i)) {
      if (blobCount_ >= blobs_.size()) {
        overflow = true;
        r.blob = -1;
        continue;
      }
      r.blob = static_cast<std::int32_t>(blobCount_);
      Blob& b = blobs_[blobCount_];
      b = Blob{};
      b.color = static_cast<SymbolicColor>(r.color);
      b.x0 = r.x0;
      b.x1 = r.x1;
      b.y0 = r.y;
      b.y1 = r.y;
      b.firstRun = root;
      sums_[blobCount_] = {0, 0};
      ++blobCount_;
    } else {
      r.blob = runs_[static_cast<std::size_t>(root)].blob;
      if (r.blob < 0) continue;
    }
    Blob& b = blobs_[static_cast<std::size_t>(r.blob)];
    const std::int32_t length = r.x1 - r.x0 + 1;
    b.area += length;
    b.x0 = std::min<std::int32_t>(b.x0, r.x0);
    b.x1 = std::max<std::int32_t>(b.x1, r.x1);
    b.y1 = std::max<std::int32_t>(b.y1, r.y);  // runs come in row order, so y0 is the first
    auto& s = sums_[static_cast<std::size_t>(r.blob)];
    s[0] += static_cast<std::int64_t>(r.x0 + r.x1) * length;
    s[1] += static_cast<std::int64_t>(r.y) * length;
  }
  for (std::size_t i = 0; i < blobCount_; ++i) {
    Blob& b = blobs_[i];
    b.cx = static_cast<float>(static_cast<double>(sums_[i][0]) / (2.0 * b.area));
    b.cy = static_cast<float>(static_cast<double>(sums_[i][1]) / b.area);
    b.touchesLeft = b.x0 == 0;
    b.touchesRight = b.x1 == width_ - 1;
    b.touchesTop = b.y0 == firstRow_;  // cut by the image top or by the sky line
    b.touchesBottom = b.y1 == height_ - 1;
    if (b.area < limits_.minListedArea) continue;
    const auto c = static_cast<std::size_t>(b.color);
    byColor_[c][colorCount_[c]++] = static_cast<std::int32_t>(i);
  }
  for (std::size_t c = 1; c <= kSymbolicColorCount; ++c) {
    auto* first = byColor_[c].data();
    std::sort(first, first + colorCount_[c], [this](std::int32_t a, std::int32_t b) {
      const std::int32_t areaA = blobs_[static_cast<std::size_t>(a)].area;
      const std::int32_t areaB = blobs_[static_cast<std::size_t>(b)].area;
      return areaA != areaB ? areaA > areaB : a < b;
    });
  }
  if (overflow) ++overflows_;
}

}  // namespace trot::vision
