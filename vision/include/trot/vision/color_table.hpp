#pragma once
// The colour table of Jolly Pochie's report (ch. 2): 64 x 64 x 64 cells indexed by the top six
// bits of Y, U and V. A cell holds a bit mask of symbolic colours (colorBit()), so that one YUV
// value may be several colours at once (the shade of the ball is orange and red).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "trot/representations/symbolic_color.hpp"

namespace trot::vision {

using ColorMask = std::uint16_t;
constexpr ColorMask kAllColorsMask = static_cast<ColorMask>((1U << kSymbolicColorCount) - 1U);

class ColorTable {
 public:
  static constexpr int kBitsPerChannel = 6;
  static constexpr int kCellsPerChannel = 1 << kBitsPerChannel;
  static constexpr std::size_t kCellCount = std::size_t{1} << (3 * kBitsPerChannel);

  ColorTable() : cells_(kCellCount, 0) {}

  static constexpr std::size_t cellIndex(int yCell, int uCell, int vCell) {
    return (static_cast<std::size_t>(yCell) << (2 * kBitsPerChannel)) |
           (static_cast<std::size_t>(uCell) << kBitsPerChannel) | static_cast<std::size_t>(vCell);
  }
  static constexpr std::size_t indexOf(std::uint8_t y, std::uint8_t u, std::uint8_t v) {
    return cellIndex(y >> 2, u >> 2, v >> 2);
  }

  ColorMask lookup(std::uint8_t y, std::uint8_t u, std::uint8_t v) const { return cells_[indexOf(y, u, v)]; }
  ColorMask cell(std::size_t index) const { return cells_[index]; }
  void setCell(std::size_t index, ColorMask mask) { cells_[index] = mask & kAllColorsMask; }
  void addColor(std::size_t index, SymbolicColor color) { cells_[index] |= colorBit(color); }
  const ColorMask* data() const { return cells_.data(); }

  // Cells that hold at least one colour / more than one colour.
  std::size_t labelledCells() const;
  std::size_t multiLabelCells() const;
  bool empty() const { return labelledCells() == 0; }

  bool operator==(const ColorTable& other) const { return cells_ == other.cells_; }

 private:
  std::vector<ColorMask> cells_;
};

constexpr bool hasColor(ColorMask mask, SymbolicColor color) { return (mask & colorBit(color)) != 0; }

}  // namespace trot::vision
