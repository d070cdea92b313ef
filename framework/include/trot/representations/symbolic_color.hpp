#pragma once
// The symbolic colours of the Four-Legged League field (Jolly Pochie, ch. 2). The numeric codes
// are also the label-image values (0 = unlabelled) used by the simulator's ground truth and by
// the colour-table trainer's masks, so they must never be renumbered.
#include <array>
#include <cstdint>
#include <string_view>

namespace trot {

enum class SymbolicColor : std::uint8_t {
  None = 0,
  White = 1,
  Green = 2,
  DarkBlue = 3,
  LightBlue = 4,
  Orange = 5,
  Yellow = 6,
  Red = 7,
  Pink = 8,
  Black = 9,
};
constexpr std::size_t kSymbolicColorCount = 9;  // excluding None

constexpr std::array<std::string_view, kSymbolicColorCount + 1> kSymbolicColorNames = {
    "none", "white", "green", "dark_blue", "light_blue", "orange", "yellow", "red", "pink", "black"};

constexpr std::string_view symbolicColorName(SymbolicColor c) {
  const auto i = static_cast<std::size_t>(c);
  return i < kSymbolicColorNames.size() ? kSymbolicColorNames[i] : std::string_view("?");
}
// Bit of a colour in a colour-table entry mask (an entry may hold several colours).
constexpr std::uint16_t colorBit(SymbolicColor c) {
  return c == SymbolicColor::None ? 0 : static_cast<std::uint16_t>(1U << (static_cast<unsigned>(c) - 1U));
}

}  // namespace trot
