#include "trot/vision/color_table.hpp"

#include <algorithm>
#include <bit>

namespace trot::vision {

std::size_t ColorTable::labelledCells() const {
  return static_cast<std::size_t>(std::count_if(cells_.begin(), cells_.end(), [](ColorMask m) { return m != 0; }));
}

std::size_t ColorTable::multiLabelCells() const {
  return static_cast<std::size_t>(
      std::count_if(cells_.begin(), cells_.end(), [](ColorMask m) { return std::popcount(m) > 1; }));
}

}  // namespace trot::vision
