#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "trot/vision/color_table_file.hpp"
#include "vision_test_support.hpp"

namespace trot::vision {
namespace {
using testing::kNeutral;
using testing::kOrangeRedLevel;

std::string errorOf(const std::vector<std::uint8_t>& bytes, ColorTable& table) {
  try {
    parseColorTable(bytes.data(), bytes.size(), "t.ctab", table);
  } catch (const ColorTableError& e) {
    return e.what();
  }
  return {};
}

TEST(ColorTable, IndexesTopSixBitsOfEachChannel) {
  ColorTable table;
  table.setCell(ColorTable::cellIndex(10, 20, 30), colorBit(SymbolicColor::Green));
  EXPECT_EQ(table.lookup(40, 80, 120), colorBit(SymbolicColor::Green));
  EXPECT_EQ(table.lookup(43, 83, 123), colorBit(SymbolicColor::Green));
  EXPECT_EQ(table.lookup(44, 80, 120), 0);
  EXPECT_EQ(table.lookup(40, 79, 120), 0);
}

TEST(ColorTable, EntryHoldsSeveralColours) {
  const ColorTable table = testing::paletteTable();
  const ColorMask shade = table.lookup(kOrangeRedLevel, kNeutral, kNeutral);
  EXPECT_TRUE(hasColor(shade, SymbolicColor::Orange));
  EXPECT_TRUE(hasColor(shade, SymbolicColor::Red));
  EXPECT_FALSE(hasColor(shade, SymbolicColor::Yellow));
  EXPECT_EQ(table.multiLabelCells(), 1U);
  EXPECT_EQ(table.labelledCells(), kSymbolicColorCount + 1);
}

TEST(ColorTable, SetCellDropsBitsBeyondTheColours) {
  ColorTable table;
  table.setCell(5, 0xFFFF);
  EXPECT_EQ(table.cell(5), kAllColorsMask);
}

TEST(ColorTableFile, RoundTripsExactly) {
  const ColorTable table = testing::paletteTable();
  const auto bytes = serializeColorTable(table);
  ColorTable loaded;
  parseColorTable(bytes.data(), bytes.size(), "t.ctab", loaded);
  EXPECT_EQ(loaded, table);
  // Run-length coding keeps a sparse table small.
  EXPECT_LT(bytes.size(), 400U);
}

TEST(ColorTableFile, EveryTruncationIsRefusedAndKeepsThePreviousTable) {
  const auto bytes = serializeColorTable(testing::paletteTable());
  ColorTable previous;
  previous.setCell(7, colorBit(SymbolicColor::Pink));
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    ColorTable table = previous;
    const std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
    const std::string error = errorOf(cut, table);
    ASSERT_FALSE(error.empty()) << "prefix of " << n << " bytes accepted";
    EXPECT_NE(error.find("t.ctab: offset"), std::string::npos) << error;
    EXPECT_EQ(table, previous);
  }
  ColorTable table;
  const std::vector<std::uint8_t> cut(bytes.begin(), bytes.end() - 2);
  EXPECT_NE(errorOf(cut, table).find("truncated"), std::string::npos) << errorOf(cut, table);
}

TEST(ColorTableFile, RefusesWrongMagicVersionNamesAndTrailingBytes) {
  const auto good = serializeColorTable(testing::paletteTable());
  ColorTable table;
  auto bytes = good;
  bytes[0] = 'X';
  EXPECT_NE(errorOf(bytes, table).find("magic"), std::string::npos);
  bytes = good;
  bytes[8] = 2;
  const std::string version = errorOf(bytes, table);
  EXPECT_NE(version.find("offset 8: version: unsupported version 2"), std::string::npos) << version;
  bytes = good;
  bytes[13] = 'W';  // first letter of "white"
  const std::string name = errorOf(bytes, table);
  EXPECT_NE(name.find("color_names[0]"), std::string::npos) << name;
  bytes = good;
  bytes.push_back(0);
  EXPECT_NE(errorOf(bytes, table).find("unexpected bytes"), std::string::npos);
}

TEST(ColorTableFile, EveryFlippedBitIsRefused) {
  const auto good = serializeColorTable(testing::paletteTable());
  for (std::size_t i = 0; i < good.size(); ++i) {
    for (int bit = 0; bit < 8; bit += 3) {
      auto bytes = good;
      bytes[i] = static_cast<std::uint8_t>(bytes[i] ^ (1U << bit));
      ColorTable table;
      EXPECT_FALSE(errorOf(bytes, table).empty()) << "flip at byte " << i << " bit " << bit << " accepted";
      EXPECT_EQ(table, ColorTable{});
    }
  }
}

TEST(ColorTableFile, ChecksumCatchesAValidLookingChange) {
  auto bytes = serializeColorTable(testing::paletteTable());
  // The last run (the empty cells after the highest labelled one) has mask 0; making it white
  // passes every field check, so only the CRC can see it.
  const std::size_t lastMask = bytes.size() - 4 - 2;
  ASSERT_EQ(bytes[lastMask], 0);
  bytes[lastMask] = 1;
  ColorTable table;
  const std::string error = errorOf(bytes, table);
  EXPECT_NE(error.find("crc32: checksum mismatch"), std::string::npos) << error;
}

TEST(ColorTableFile, FilesLoadAndFailedLoadsKeepTheTable) {
  const auto dir = std::filesystem::temp_directory_path() / "trot_vision_ct";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "t.ctab").string();
  saveColorTable(path, testing::paletteTable());
  ColorTable table;
  loadColorTable(path, table);
  EXPECT_EQ(table, testing::paletteTable());
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << "TROTCTAB";
  }
  try {
    loadColorTable(path, table);
    FAIL() << "truncated file loaded";
  } catch (const ColorTableError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  EXPECT_EQ(table, testing::paletteTable());
  EXPECT_THROW(loadColorTable((dir / "missing.ctab").string(), table), ColorTableError);
  EXPECT_EQ(table, testing::paletteTable());
}

}  // namespace
}  // namespace trot::vision
