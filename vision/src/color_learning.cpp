#include "trot/vision/color_learning.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace trot::vision {

std::vector<std::uint8_t> yuyvToYuv(const std::uint8_t* yuyv, std::size_t pixels) {
  std::vector<std::uint8_t> yuv(pixels * 3);
  for (std::size_t p = 0; p < pixels; ++p) {
    const std::size_t pair = p & ~std::size_t{1};
    yuv[p * 3] = yuyv[p * 2];
    yuv[p * 3 + 1] = yuyv[pair * 2 + 1];
    yuv[p * 3 + 2] = yuyv[pair * 2 + 3];
  }
  return yuv;
}

ColorSamples::ColorSamples() {
  for (std::size_t c = 0; c <= kSymbolicColorCount; ++c) counts_[c].assign(ColorTable::kCellCount, 0);
}

void ColorSamples::add(std::uint8_t y, std::uint8_t u, std::uint8_t v, SymbolicColor color, std::uint32_t count) {
  const auto c = static_cast<std::size_t>(color);
  if (c == 0 || c > kSymbolicColorCount) return;
  counts_[c][ColorTable::indexOf(y, u, v)] += count;
  totals_[c] += count;
}

void ColorSamples::addImage(const std::uint8_t* yuv, const std::uint8_t* labels, std::size_t pixels,
                            bool unlabelledIsBackground) {
  const auto scaled = [](std::uint8_t value, float factor, float centre) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(centre + (value - centre) * factor), 0L, 255L));
  };
  for (std::size_t i = 0; i < pixels; ++i, yuv += 3) {
    const bool background = labels[i] == kBackgroundLabel || (labels[i] == 0 && unlabelledIsBackground);
    if (!background && (labels[i] == 0 || labels[i] > kSymbolicColorCount)) continue;
    const std::size_t label = background ? 0 : labels[i];
    addPixel(yuv[0], yuv[1], yuv[2], label);
    if (background || (scaledColours_ != 0 && !hasColor(scaledColours_, static_cast<SymbolicColor>(label)))) continue;
    for (std::size_t k = 1; k < lightFactors_.size(); ++k) {
      const float f = lightFactors_[k];
      addPixel(scaled(yuv[0], f, 0.0F), scaled(yuv[1], f, 128.0F), scaled(yuv[2], f, 128.0F), label);
    }
  }
}

void ColorSamples::addPixel(std::uint8_t y, std::uint8_t u, std::uint8_t v, std::size_t label) {
  ++counts_[label][ColorTable::indexOf(y, u, v)];
  ++totals_[label];
}

void ColorSamples::setLightFactors(const std::vector<float>& factors, ColorMask colours) {
  scaledColours_ = colours;
  for (const float f : factors)
    if (!(f > 0.0F && f <= 4.0F)) throw std::invalid_argument("light factor " + std::to_string(f) + " outside (0, 4]");
  lightFactors_ = {1.0F};
  for (const float f : factors)
    if (f != 1.0F) lightFactors_.push_back(f);
}

std::uint32_t ColorSamples::count(SymbolicColor color, std::size_t cell) const {
  const auto c = static_cast<std::size_t>(color);
  return c == 0 || c > kSymbolicColorCount ? 0 : counts_[c][cell];
}

std::uint64_t ColorSamples::total() const {
  return std::accumulate(totals_.begin() + 1, totals_.end(), std::uint64_t{0});
}

ColorTable learnColorTable(const ColorSamples& samples, const LearningParameters& parameters) {
  constexpr int n = ColorTable::kCellsPerChannel;
  const int radius = std::clamp(parameters.radius, 0, 15);
  const int r2max = radius * radius;
  // Squared distance from every cell to the nearest sample cell of each colour, capped at the
  // radius: only the neighbourhood of each sample is visited.
  constexpr std::uint8_t kFar = 255;
  std::array<std::vector<std::uint8_t>, kSymbolicColorCount + 1> nearest;
  // A cell sampled both as background and as colours belongs to the majority: the colours seed
  // it only when their samples there outnumber the background's (by backgroundRatio), the
  // background otherwise. (Under varied light the bright hall and the darkest white share cells; the
  // hall is far more common there, and a tie must not make it white.)
  const double ratio = std::max(parameters.backgroundRatio, 1.0F);
  const auto backgroundOwns = [&](std::size_t cell) {
    std::uint64_t colours = 0;
    for (std::size_t c = 1; c <= kSymbolicColorCount; ++c) colours += samples.counts_[c][cell];
    return static_cast<double>(colours) < ratio * static_cast<double>(samples.counts_[0][cell]);
  };
  for (std::size_t c = 0; c <= kSymbolicColorCount; ++c) {
    nearest[c].assign(ColorTable::kCellCount, kFar);
    const auto& counts = samples.counts_[c];
    for (std::size_t cell = 0; cell < ColorTable::kCellCount; ++cell) {
      if (counts[cell] < std::max<std::uint32_t>(parameters.minSamplesPerCell, 1)) continue;
      if (samples.counts_[0][cell] != 0 && backgroundOwns(cell) != (c == 0)) continue;
      const int y = static_cast<int>(cell >> 12);
      const int u = static_cast<int>((cell >> 6) & 63U);
      const int v = static_cast<int>(cell & 63U);
      for (int dy = -radius; dy <= radius; ++dy) {
        const int yy = y + dy;
        if (yy < 0 || yy >= n) continue;
        for (int du = -radius; du <= radius; ++du) {
          const int uu = u + du;
          if (uu < 0 || uu >= n) continue;
          for (int dv = -radius; dv <= radius; ++dv) {
            const int vv = v + dv;
            const int d2 = dy * dy + du * du + dv * dv;
            if (vv < 0 || vv >= n || d2 > r2max) continue;
            auto& slot = nearest[c][ColorTable::cellIndex(yy, uu, vv)];
            slot = std::min(slot, static_cast<std::uint8_t>(d2));
          }
        }
      }
    }
  }
  ColorTable table;
  const float margin = std::max(parameters.multiLabelMargin, 0.0F);
  for (std::size_t cell = 0; cell < ColorTable::kCellCount; ++cell) {
    int best = kFar;
    for (std::size_t c = 1; c <= kSymbolicColorCount; ++c) best = std::min<int>(best, nearest[c][cell]);
    if (best == kFar || nearest[0][cell] < best) continue;  // nearer to background: no colour
    const float limit = std::sqrt(static_cast<float>(best)) + margin;
    const float limit2 = limit * limit + 1e-4F;
    ColorMask mask = 0;
    for (std::size_t c = 1; c <= kSymbolicColorCount; ++c)
      if (nearest[c][cell] != kFar && static_cast<float>(nearest[c][cell]) <= limit2)
        mask = static_cast<ColorMask>(mask | colorBit(static_cast<SymbolicColor>(c)));
    table.setCell(cell, mask);
  }
  return table;
}

void ColorScore::addImage(const ColorTable& table, const std::uint8_t* yuv, const std::uint8_t* labels,
                          std::size_t pixels) {
  for (std::size_t i = 0; i < pixels; ++i, yuv += 3) {
    const std::size_t c = labels[i];
    if (c == 0 || c > kSymbolicColorCount) continue;
    const ColorMask mask = table.lookup(yuv[0], yuv[1], yuv[2]);
    const ColorMask bit = colorBit(static_cast<SymbolicColor>(c));
    ++labelled[c];
    if ((mask & bit) != 0) ++correct[c];
    if (mask == bit) ++exclusive[c];
    if (mask == 0) ++unclassified[c];
  }
}

std::uint64_t ColorScore::labelledTotal() const {
  return std::accumulate(labelled.begin(), labelled.end(), std::uint64_t{0});
}
std::uint64_t ColorScore::correctTotal() const {
  return std::accumulate(correct.begin(), correct.end(), std::uint64_t{0});
}
double ColorScore::accuracy() const {
  const std::uint64_t all = labelledTotal();
  return all == 0 ? 0.0 : static_cast<double>(correctTotal()) / static_cast<double>(all);
}
double ColorScore::accuracy(SymbolicColor color) const {
  const auto c = static_cast<std::size_t>(color);
  return labelled[c] == 0 ? 0.0 : static_cast<double>(correct[c]) / static_cast<double>(labelled[c]);
}

void ColorConfusion::addImage(const ColorTable& table, const std::uint8_t* yuv, const std::uint8_t* labels,
                              std::size_t pixels, bool unlabelledIsBackground) {
  for (std::size_t i = 0; i < pixels; ++i, yuv += 3) {
    std::size_t row = labels[i];
    if (row == kBackgroundLabel) row = 0;
    if (row > kSymbolicColorCount || (labels[i] == 0 && !unlabelledIsBackground)) continue;
    const ColorMask mask = table.lookup(yuv[0], yuv[1], yuv[2]);
    std::size_t column = 0;
    if (row != 0 && hasColor(mask, static_cast<SymbolicColor>(row)))
      column = row;
    else
      for (std::size_t c = 1; c <= kSymbolicColorCount && column == 0; ++c)
        if (hasColor(mask, static_cast<SymbolicColor>(c))) column = c;
    ++counts[row][column];
    if ((mask & (mask - 1)) != 0) ++multi[row];
  }
}

std::uint64_t ColorConfusion::rowTotal(std::size_t row) const {
  return std::accumulate(counts[row].begin(), counts[row].end(), std::uint64_t{0});
}

}  // namespace trot::vision
