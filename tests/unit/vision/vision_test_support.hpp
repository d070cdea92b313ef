#pragma once
// Crafted test frames: every symbolic colour gets its own Y level (U = V = 128), so that each
// pixel of a YUYV frame can take any colour independently of its pair partner.
#include <cmath>
#include <cstdint>
#include <vector>

#include "trot/vision/color_table.hpp"

namespace trot::vision::testing {

constexpr std::uint8_t kNeutral = 128;
// Y level of a colour code (0 = none gets its own unlabelled level).
constexpr std::uint8_t levelOf(SymbolicColor c) { return static_cast<std::uint8_t>(8 + 20 * static_cast<int>(c)); }
// A level that the palette table maps to orange and red at once (the ball's shade).
constexpr std::uint8_t kOrangeRedLevel = 236;

inline ColorTable paletteTable() {
  ColorTable table;
  for (int c = 1; c <= static_cast<int>(kSymbolicColorCount); ++c)
    table.setCell(ColorTable::indexOf(levelOf(static_cast<SymbolicColor>(c)), kNeutral, kNeutral),
                  colorBit(static_cast<SymbolicColor>(c)));
  table.setCell(ColorTable::indexOf(kOrangeRedLevel, kNeutral, kNeutral),
                colorBit(SymbolicColor::Orange) | colorBit(SymbolicColor::Red));
  return table;
}

struct TestImage {
  int width = 208;
  int height = 160;
  std::vector<std::uint8_t> yuyv;
  TestImage(int w = 208, int h = 160, SymbolicColor background = SymbolicColor::None)
      : width(w), height(h), yuyv(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 2, kNeutral) {
    fill(background);
  }
  void setLevel(int x, int y, std::uint8_t level) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    yuyv[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 2] = level;
  }
  void set(int x, int y, SymbolicColor c) { setLevel(x, y, levelOf(c)); }
  void fill(SymbolicColor c) { rect(0, 0, width - 1, height - 1, c); }
  void rect(int x0, int y0, int x1, int y1, SymbolicColor c) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) set(x, y, c);
  }
  // Pixels whose centre lies within the circle.
  void disc(float cx, float cy, float r, SymbolicColor c) {
    for (int y = static_cast<int>(cy - r) - 1; y <= static_cast<int>(cy + r) + 1; ++y)
      for (int x = static_cast<int>(cx - r) - 1; x <= static_cast<int>(cx + r) + 1; ++x)
        if ((static_cast<float>(x) - cx) * (static_cast<float>(x) - cx) +
                (static_cast<float>(y) - cy) * (static_cast<float>(y) - cy) <=
            r * r)
          set(x, y, c);
  }
  const std::uint8_t* data() const { return yuyv.data(); }
};

}  // namespace trot::vision::testing
