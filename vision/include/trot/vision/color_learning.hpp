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

// The label of pixels painted "background" (hall, robot bodies, anything of no colour class):
// always negative samples, whether or not unlabelled pixels are.
constexpr std::uint8_t kBackgroundLabel = 10;

// A YUYV image as three bytes per pixel (each pixel with its pair's U and V), the layout the
// samples and the label tool read.
std::vector<std::uint8_t> yuyvToYuv(const std::uint8_t* yuyv, std::size_t pixels);

class ColorSamples {
 public:
  ColorSamples();
  void add(std::uint8_t y, std::uint8_t u, std::uint8_t v, SymbolicColor color, std::uint32_t count = 1);
  // Adds every labelled pixel of a YUV image (three bytes per pixel, Y U V) with its label
  // image (label codes as SymbolicColor, 0 unlabelled, kBackgroundLabel background; larger
  // values are refused by the caller). Background pixels are negative samples: a cell whose
  // nearest sample is background stays empty, so that, say, a dark wall does not take the
  // colour of the dark ball next to it. With `unlabelledIsBackground` (ground truth that labels
  // every object, as the simulator's, or images where every object was painted) label 0 counts
  // as background too.
  void addImage(const std::uint8_t* yuv, const std::uint8_t* labels, std::size_t pixels,
                bool unlabelledIsBackground = false);
  // Light factors each labelled colour pixel of addImage is also counted under besides its own
  // (1): Y, U - 128 and V - 128 scaled by the factor, as a linear camera sees a surface under
  // brighter or dimmer light, so that a colour sampled in one light also covers another (a
  // beacon band brighter than any sampled). Only the colours in `colours` (all when 0);
  // background samples stay as they are, and still win cells by the majority rule. Factors
  // outside (0, 4] are refused (std::invalid_argument).
  void setLightFactors(const std::vector<float>& factors, ColorMask colours = 0);
  std::uint32_t count(SymbolicColor color, std::size_t cell) const;
  std::uint64_t total(SymbolicColor color) const { return totals_[static_cast<std::size_t>(color)]; }
  std::uint64_t total() const;

 private:
  friend ColorTable learnColorTable(const ColorSamples&, const struct LearningParameters&);
  std::array<std::vector<std::uint32_t>, kSymbolicColorCount + 1> counts_;
  std::array<std::uint64_t, kSymbolicColorCount + 1> totals_{};
  std::vector<float> lightFactors_{1.0F};
  ColorMask scaledColours_ = 0;
  void addPixel(std::uint8_t y, std::uint8_t u, std::uint8_t v, std::size_t label);
};

struct LearningParameters {
  int radius = 4;                  // cells (one cell is 4 levels of Y, U or V)
  float multiLabelMargin = 0.75F;  // cells: colours this much further than the nearest also apply
  std::uint32_t minSamplesPerCell = 1;
  // A cell sampled both as background and as colours takes the colours only when their samples
  // outnumber the background's by this factor (1: a plain majority); else the background's.
  float backgroundRatio = 1.0F;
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

// Per-colour confusion of a table on labelled images: row = the pixel's label (0: background),
// column = what the table says (0: no colour; a colour: the label's own when the cell holds it,
// else the cell's first colour). `multi` counts, per row, pixels whose cell has several colours.
struct ColorConfusion {
  static constexpr std::size_t kSize = kSymbolicColorCount + 1;
  std::array<std::array<std::uint64_t, kSize>, kSize> counts{};
  std::array<std::uint64_t, kSize> multi{};
  // Pixels labelled kBackgroundLabel are background rows; so are unlabelled ones with
  // `unlabelledIsBackground`, else they are skipped.
  void addImage(const ColorTable& table, const std::uint8_t* yuv, const std::uint8_t* labels, std::size_t pixels,
                bool unlabelledIsBackground);
  std::uint64_t rowTotal(std::size_t row) const;
};

}  // namespace trot::vision
