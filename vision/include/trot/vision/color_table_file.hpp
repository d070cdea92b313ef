#pragma once
// The colour-table file (format documented in vision/README.md, "Colour-table file"): a
// header with magic, version and cell layout, the colour names in bit order, the cells
// run-length encoded, and a CRC-32 over everything before it. Any defect is refused with a
// ColorTableError that names the file, the byte offset, the field and what was allowed.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "trot/vision/color_table.hpp"

namespace trot::vision {

class ColorTableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

constexpr std::uint16_t kColorTableFormatVersion = 1;

std::vector<std::uint8_t> serializeColorTable(const ColorTable& table);
// Parses into `out` only when the whole file checks; on error `out` is untouched.
void parseColorTable(const std::uint8_t* data, std::size_t size, const std::string& sourceName, ColorTable& out);

void saveColorTable(const std::string& path, const ColorTable& table);
// Loads into `out` only when the file is complete and correct: a failed load keeps the
// previous table.
void loadColorTable(const std::string& path, ColorTable& out);

}  // namespace trot::vision
