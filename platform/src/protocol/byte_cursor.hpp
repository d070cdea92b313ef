#pragma once
// Little-endian field cursors over buffers whose size the caller has checked: the one place the
// wire codecs (GameController, bridge) turn fields into bytes and back.
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

namespace trot::protocol {

struct ByteReader {
  const std::uint8_t* p;
  std::size_t at = 0;
  std::uint8_t u8() { return p[at++]; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::int64_t i64() { return static_cast<std::int64_t>(le(8)); }
  float f32() { return std::bit_cast<float>(u32()); }
  template <std::size_t N>
  void chars(std::array<char, N>& out) {
    for (auto& c : out) c = static_cast<char>(p[at++]);
  }

 private:
  std::uint64_t le(int bytes) {
    std::uint64_t v = 0;
    for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | p[at + static_cast<std::size_t>(i)];
    at += static_cast<std::size_t>(bytes);
    return v;
  }
};

struct ByteWriter {
  std::uint8_t* p;
  std::size_t at = 0;
  void u8(std::uint8_t v) { p[at++] = v; }
  void u16(std::uint16_t v) { le(v, 2); }
  void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  void u32(std::uint32_t v) { le(v, 4); }
  void i64(std::int64_t v) { le(static_cast<std::uint64_t>(v), 8); }
  void f32(float f) { u32(std::bit_cast<std::uint32_t>(f)); }
  template <std::size_t N>
  void chars(const std::array<char, N>& in) {
    for (char c : in) p[at++] = static_cast<std::uint8_t>(c);
  }
  void zeros(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) p[at++] = 0;
  }

 private:
  void le(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) p[at++] = static_cast<std::uint8_t>(v >> (8 * i));
  }
};

}  // namespace trot::protocol
