// CRC-32 as zlib computes it: the standard check value, chaining over split buffers at every
// split point and length (the sliced loop and the byte tail must agree).
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "trot/util/crc32.hpp"

namespace {
TEST(Crc32, MatchesZlibCheckValues) {
  EXPECT_EQ(trot::crc32("123456789", 9), 0xCBF43926U);
  std::vector<std::uint8_t> bytes(768);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i);
  EXPECT_EQ(trot::crc32(bytes.data(), bytes.size()), 0xB0C0DF2AU);  // zlib.crc32(bytes(range(256)) * 3)
  EXPECT_EQ(trot::crc32(nullptr, 0), 0U);
}

TEST(Crc32, ChainsOverEverySplit) {
  std::vector<std::uint8_t> bytes(41);
  std::iota(bytes.begin(), bytes.end(), std::uint8_t{7});
  for (std::size_t length = 0; length <= bytes.size(); ++length) {
    const std::uint32_t whole = trot::crc32(bytes.data(), length);
    for (std::size_t split = 0; split <= length; ++split) {
      const std::uint32_t first = trot::crc32(bytes.data(), split);
      EXPECT_EQ(trot::crc32(bytes.data() + split, length - split, first), whole) << length << " " << split;
    }
  }
}
}  // namespace
