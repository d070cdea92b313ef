#include <gtest/gtest.h>

#include <thread>

#include "trot/framework/latest_value.hpp"
#include "trot/framework/serialize.hpp"

namespace {
struct Pair {
  std::uint64_t a = 0;
  std::uint64_t b = 0;  // always equal to a: a torn read would show
};
struct Nested {
  float x = 0.0F;
  std::array<std::int16_t, 3> values{};
  trot::FixedVector<std::uint8_t, 8> bytes;
  TROT_FIELDS(x, values, bytes)
};
}  // namespace

TEST(LatestValue, ReaderSeesOnlyNewValuesOnce) {
  trot::LatestValue<int> buffer;
  EXPECT_FALSE(buffer.update());
  buffer.publish(7);
  EXPECT_TRUE(buffer.update());
  EXPECT_EQ(buffer.readSlot(), 7);
  EXPECT_FALSE(buffer.update());
  buffer.publish(8);
  buffer.publish(9);
  EXPECT_TRUE(buffer.update());
  EXPECT_EQ(buffer.readSlot(), 9);
}

TEST(LatestValue, NoTornValuesUnderConcurrency) {
  trot::LatestValue<Pair> buffer;
  constexpr std::uint64_t kCount = 200000;
  std::thread writer([&] {
    for (std::uint64_t i = 1; i <= kCount; ++i) {
      Pair& slot = buffer.writeSlot();
      slot.a = i;
      slot.b = i;
      buffer.publish();
    }
  });
  std::uint64_t last = 0;
  while (last < kCount) {
    if (!buffer.update()) continue;
    const Pair& p = buffer.readSlot();
    ASSERT_EQ(p.a, p.b);
    ASSERT_GE(p.a, last);
    last = p.a;
  }
  writer.join();
}

TEST(Serialize, RoundTripsNestedFieldsAndRejectsOversizedVectors) {
  Nested in;
  in.x = 1.5F;
  in.values = {1, -2, 3};
  in.bytes.push_back(9);
  in.bytes.push_back(8);
  std::array<std::uint8_t, 64> buffer{};
  trot::ByteWriter out(buffer.data(), buffer.size());
  trot::writeValue(out, in);
  ASSERT_FALSE(out.failed());
  EXPECT_EQ(out.size(), 4U + 6U + 4U + 2U);
  Nested back;
  trot::ByteReader reader(buffer.data(), out.size());
  trot::readValue(reader, back);
  EXPECT_FALSE(reader.failed());
  EXPECT_EQ(back.x, 1.5F);
  EXPECT_EQ(back.values[1], -2);
  ASSERT_EQ(back.bytes.size(), 2U);
  EXPECT_EQ(back.bytes[1], 8);
  // A corrupt length larger than the capacity is refused, not trusted.
  buffer[10] = 200;
  trot::ByteReader corrupt(buffer.data(), out.size());
  trot::readValue(corrupt, back);
  EXPECT_TRUE(corrupt.failed());
}

TEST(Serialize, WriterRefusesToOverflow) {
  std::array<std::uint8_t, 3> small{};
  trot::ByteWriter out(small.data(), small.size());
  trot::writeValue(out, std::uint32_t{5});
  EXPECT_TRUE(out.failed());
}
