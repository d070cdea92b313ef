#pragma once
// Walks TROT_FIELDS structs to write them as little-endian bytes, field by field, so logs are
// byte-identical across runs (no padding bytes) and readable by the same code in replay.
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "trot/framework/fields.hpp"
#include "trot/framework/fixed_vector.hpp"

namespace trot {

// Appends to a caller-owned buffer; never allocates. Overflow sets failed() and stops writing.
class ByteWriter {
 public:
  ByteWriter(std::uint8_t* buffer, std::size_t capacity) : buffer_(buffer), capacity_(capacity) {}
  void raw(const void* data, std::size_t size) {
    if (failed_ || size_ + size > capacity_) {
      failed_ = true;
      return;
    }
    std::memcpy(buffer_ + size_, data, size);
    size_ += size;
  }
  // Overwrites bytes already written (e.g. a length reserved before its body).
  void patch(std::size_t at, const void* data, std::size_t size) {
    if (!failed_ && at + size <= size_) std::memcpy(buffer_ + at, data, size);
  }
  std::size_t size() const { return size_; }
  bool failed() const { return failed_; }

 private:
  std::uint8_t* buffer_;
  std::size_t capacity_;
  std::size_t size_ = 0;
  bool failed_ = false;
};

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  void raw(void* out, std::size_t size) {
    if (failed_ || offset_ + size > size_) {
      failed_ = true;
      std::memset(out, 0, size);
      return;
    }
    std::memcpy(out, data_ + offset_, size);
    offset_ += size;
  }
  std::size_t remaining() const { return size_ - offset_; }
  // Takes `size` bytes in place (no copy); nullptr when fewer remain.
  const std::uint8_t* take(std::size_t size) {
    if (failed_ || offset_ + size > size_) {
      failed_ = true;
      return nullptr;
    }
    const std::uint8_t* at = data_ + offset_;
    offset_ += size;
    return at;
  }
  std::size_t offset() const { return offset_; }
  bool failed() const { return failed_; }
  void fail() { failed_ = true; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
  bool failed_ = false;
};

template <class T>
void writeValue(ByteWriter& out, const T& value);
template <class T>
void readValue(ByteReader& in, T& value);

namespace detail {
template <class T>
struct IsStdArray : std::false_type {};
template <class T, std::size_t N>
struct IsStdArray<std::array<T, N>> : std::true_type {};
template <class T>
struct IsFixedVector : std::false_type {};
template <class T, std::size_t N>
struct IsFixedVector<FixedVector<T, N>> : std::true_type {};
}  // namespace detail

template <class T>
void writeValue(ByteWriter& out, const T& value) {
  if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
    static_assert(std::endian::native == std::endian::little, "log format is little-endian");
    out.raw(&value, sizeof value);
  } else if constexpr (detail::IsStdArray<T>::value) {
    for (const auto& item : value) writeValue(out, item);
  } else if constexpr (detail::IsFixedVector<T>::value) {
    writeValue(out, value.sizeRef());
    for (const auto& item : value) writeValue(out, item);
  } else if constexpr (HasFields<T>) {
    std::apply([&](const auto&... field) { (writeValue(out, field), ...); }, value.fields());
  } else {
    static_assert(sizeof(T) == 0, "type has no TROT_FIELDS");
  }
}

template <class T>
void readValue(ByteReader& in, T& value) {
  if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
    in.raw(&value, sizeof value);
  } else if constexpr (detail::IsStdArray<T>::value) {
    for (auto& item : value) readValue(in, item);
  } else if constexpr (detail::IsFixedVector<T>::value) {
    std::uint32_t n = 0;
    readValue(in, n);
    if (n > T::kCapacity) {
      in.fail();
      return;
    }
    value.resize(n);
    for (auto& item : value) readValue(in, item);
  } else if constexpr (HasFields<T>) {
    std::apply([&](auto&... field) { (readValue(in, field), ...); }, value.fields());
  } else {
    static_assert(sizeof(T) == 0, "type has no TROT_FIELDS");
  }
}

}  // namespace trot
