#pragma once
// Nearest-neighbour colour-table learning (Jolly Pochie, ch. 2). Labelled pixels are counted per
// table cell and colour. Each cell then takes the colour of its nearest labelled cell, and every
// colour whose nearest labelled cell is about as near, which gives the multi-label entries
// where two colours meet (the dark orange of a ball's shade next to red). As in the report's
// faster tool, a sample influences only cells within `radius` of it: cells with no sample that
// near stay unlabelled.
#include <array>
#include <cstdint>
#include <vector>

#include "trot/vision/color_table.hpp"

namespace trot::vision {

class ColorSamples {
 public:
  ColorSamples();
  void add(std::uint8_t y, std::uint8_t u, std::uint8_t v, SymbolicColor color, std::uint32_t count = 1);
  // Adds every labelled pixel of a YUV image (three bytes per pixel, Y U V) with its label
  // image (label codes as SymbolicColor, 0 unlabelled; values above 9 are refused by caller).
  // With `unlabelledIsBackground` (ground truth that labels every object, as the simulator's),
  // label 0 counts as background: a cell whose nearest sample is background stays empty, so
  // that, say, a dark wall does not take the colour of the dark ball next to it.
  void addImage(const std::uint8_t* yuv, const std::uint8_t* labels, std::size_t pixels,
                bool unlabelledIsBackground = false);
  std::uint32_t count(SymbolicColor color, std::size_t cell) const;
  std::uint64_t total(SymbolicColor color) const { return totals_[static_cast<std::size_t>(color)]; }
  std::uint64_t total() const;

 private:
  friend ColorTable learnColorTable(const ColorSamples&, const struct LearningParameters&);
  std::array<std::vector<std::uint32_t>, kSymbolicColorCount + 1> counts_;
  std::array<std::uint64_t, kSymbolicColorCount + 1> totals_{};
};

struct LearningParameters {
  int radius = 4;                 // cells (one cell is 4 levels of Y, U or V)
  float multiLabelMargin = 0.75F;  // cells: colours this much further than the nearest also apply
  std::uint32_t minSamplesPerCell = 1;
};

ColorTable learnColorTable(const ColorSamples& samples, const LearningParameters& parameters);

// Held-out scoring: a pixel counts as correct when its cell holds its labelled colour.
struct ColorScore {
  std::array<std::uint64_t, kSymbolicColorCount + 1> labelled{};
  std::array<std::uint64_t, kSymbolicColorCount + 1> correct{};    // the cell holds the label
  std::array<std::uint64_t, kSymbolicColorCount + 1> exclusive{};  // ... and nothing else
  std::array<std::uint64_t, kSymbolicColorCount + 1> unclassified{};
  void addImage(const ColorTable& table, const std::uint8_t* yuv, const std::uint8_t* labels, std::size_t pixels);
  std::uint64_t labelledTotal() const;
  std::uint64_t correctTotal() const;
  double accuracy() const;
  double accuracy(SymbolicColor c) const;
};

}  // namespace trot::vision
