// Fuzzes the colour-table file parser: any bytes may be refused, none may crash, and a refused
// file must leave the previous table untouched.
#include <cstdint>
#include <cstdlib>

#include "trot/vision/color_table_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static trot::vision::ColorTable previous = [] {
    trot::vision::ColorTable t;
    t.setCell(12345, trot::colorBit(trot::SymbolicColor::Orange));
    return t;
  }();
  trot::vision::ColorTable table = previous;
  try {
    trot::vision::parseColorTable(data, size, "fuzz.ctab", table);
    // Accepted: written out and read back, it must be the same table.
    const auto again = trot::vision::serializeColorTable(table);
    trot::vision::ColorTable reread;
    trot::vision::parseColorTable(again.data(), again.size(), "again.ctab", reread);
    if (!(reread == table)) std::abort();
  } catch (const trot::vision::ColorTableError&) {
    if (!(table == previous)) std::abort();
  }
  return 0;
}
