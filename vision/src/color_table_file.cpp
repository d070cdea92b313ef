#include "trot/vision/color_table_file.hpp"

#include <array>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "trot/util/crc32.hpp"
#include "trot/util/read_file.hpp"

namespace trot::vision {
namespace {
constexpr std::array<char, 8> kMagic = {'T', 'R', 'O', 'T', 'C', 'T', 'A', 'B'};

void putU16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xFFU));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}
void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<std::uint8_t>((v >> shift) & 0xFFU));
}

// Reads little-endian fields with bounds checks; every failure names where and what.
class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size, const std::string& source)
      : data_(data), size_(size), source_(source) {}

  [[noreturn]] void fail(std::size_t offset, const std::string& field, const std::string& what) const {
    std::ostringstream s;
    s << source_ << ": offset " << offset << ": " << field << ": " << what;
    throw ColorTableError(s.str());
  }
  void need(std::size_t bytes, const std::string& field) const {
    if (size_ - offset_ < bytes || offset_ > size_)
      fail(offset_, field,
           "file truncated (needs " + std::to_string(bytes) + " more bytes, " + std::to_string(size_ - offset_) +
               " left)");
  }
  std::uint8_t u8(const std::string& field) {
    need(1, field);
    return data_[offset_++];
  }
  std::uint16_t u16(const std::string& field) {
    need(2, field);
    const auto v = static_cast<std::uint16_t>(data_[offset_] | (data_[offset_ + 1] << 8));
    offset_ += 2;
    return v;
  }
  std::uint32_t u32(const std::string& field) {
    need(4, field);
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | data_[offset_ + static_cast<std::size_t>(i)];
    offset_ += 4;
    return v;
  }
  const std::uint8_t* bytes(std::size_t n, const std::string& field) {
    need(n, field);
    const std::uint8_t* p = data_ + offset_;
    offset_ += n;
    return p;
  }
  std::size_t offset() const { return offset_; }
  std::size_t size() const { return size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  const std::string& source_;
  std::size_t offset_ = 0;
};
}  // namespace

std::vector<std::uint8_t> serializeColorTable(const ColorTable& table) {
  std::vector<std::uint8_t> out(kMagic.begin(), kMagic.end());
  putU16(out, kColorTableFormatVersion);
  out.push_back(ColorTable::kBitsPerChannel);
  out.push_back(static_cast<std::uint8_t>(kSymbolicColorCount));
  for (std::size_t c = 1; c <= kSymbolicColorCount; ++c) {
    const std::string_view name = kSymbolicColorNames[c];
    out.push_back(static_cast<std::uint8_t>(name.size()));
    out.insert(out.end(), name.begin(), name.end());
  }
  std::vector<std::pair<std::uint32_t, ColorMask>> runs;
  for (std::size_t i = 0; i < ColorTable::kCellCount; ++i) {
    if (!runs.empty() && runs.back().second == table.cell(i))
      ++runs.back().first;
    else
      runs.emplace_back(1U, table.cell(i));
  }
  putU32(out, static_cast<std::uint32_t>(runs.size()));
  for (const auto& [length, mask] : runs) {
    putU32(out, length);
    putU16(out, mask);
  }
  putU32(out, crc32(out.data(), out.size()));
  return out;
}

void parseColorTable(const std::uint8_t* data, std::size_t size, const std::string& sourceName, ColorTable& out) {
  Reader r(data, size, sourceName);
  const std::uint8_t* magic = r.bytes(kMagic.size(), "magic");
  if (std::memcmp(magic, kMagic.data(), kMagic.size()) != 0)
    r.fail(0, "magic", "not a colour-table file (expected \"TROTCTAB\")");
  const std::size_t versionOffset = r.offset();
  const std::uint16_t version = r.u16("version");
  if (version != kColorTableFormatVersion)
    r.fail(versionOffset, "version",
           "unsupported version " + std::to_string(version) + " (this build reads version " +
               std::to_string(kColorTableFormatVersion) + ")");
  const std::size_t bitsOffset = r.offset();
  const std::uint8_t bits = r.u8("bits_per_channel");
  if (bits != ColorTable::kBitsPerChannel)
    r.fail(bitsOffset, "bits_per_channel", std::to_string(bits) + " not allowed (must be 6)");
  const std::size_t countOffset = r.offset();
  const std::uint8_t colorCount = r.u8("color_count");
  if (colorCount != kSymbolicColorCount)
    r.fail(countOffset, "color_count",
           std::to_string(colorCount) + " not allowed (must be " + std::to_string(kSymbolicColorCount) + ")");
  for (std::size_t c = 1; c <= kSymbolicColorCount; ++c) {
    const std::string field = "color_names[" + std::to_string(c - 1) + "]";
    const std::size_t nameOffset = r.offset();
    const std::uint8_t length = r.u8(field);
    const std::uint8_t* name = r.bytes(length, field);
    const std::string_view expected = kSymbolicColorNames[c];
    if (std::string_view(reinterpret_cast<const char*>(name), length) != expected)
      // Appended piece by piece: `literal + std::string` trips GCC 12's -Wrestrict false positive
      // in the cross builds.
      r.fail(nameOffset, field,
             std::string(1, '"')
                 .append(reinterpret_cast<const char*>(name), length)
                 .append("\" where bit ")
                 .append(std::to_string(c - 1))
                 .append(" must be \"")
                 .append(expected)
                 .append("\""));
  }
  const std::size_t runCountOffset = r.offset();
  const std::uint32_t runCount = r.u32("run_count");
  if (runCount == 0 || runCount > ColorTable::kCellCount)
    r.fail(runCountOffset, "run_count",
           std::to_string(runCount) + " out of range [1, " + std::to_string(ColorTable::kCellCount) + "]");
  r.need(std::size_t{runCount} * 6, "runs");
  ColorTable table;
  std::size_t cell = 0;
  for (std::uint32_t i = 0; i < runCount; ++i) {
    const std::string field = "runs[" + std::to_string(i) + "]";
    const std::size_t runOffset = r.offset();
    const std::uint32_t length = r.u32(field + ".length");
    const ColorMask mask = r.u16(field + ".mask");
    if (length == 0 || length > ColorTable::kCellCount - cell)
      r.fail(runOffset, field + ".length",
             std::to_string(length) + " out of range [1, " + std::to_string(ColorTable::kCellCount - cell) +
                 "] (runs must cover the 262144 cells exactly)");
    if ((mask & ~kAllColorsMask) != 0)
      r.fail(runOffset + 4, field + ".mask",
             std::to_string(mask) + " has bits beyond the " + std::to_string(kSymbolicColorCount) +
                 " colours (allowed [0, " + std::to_string(kAllColorsMask) + "])");
    for (std::uint32_t k = 0; k < length; ++k) table.setCell(cell++, mask);
  }
  if (cell != ColorTable::kCellCount)
    r.fail(r.offset(), "runs",
           "cover " + std::to_string(cell) + " cells, must cover " + std::to_string(ColorTable::kCellCount));
  const std::size_t crcOffset = r.offset();
  const std::uint32_t stored = r.u32("crc32");
  if (r.offset() != r.size())
    r.fail(r.offset(), "end", std::to_string(r.size() - r.offset()) + " unexpected bytes after the checksum");
  const std::uint32_t computed = crc32(data, crcOffset);
  if (stored != computed) {
    std::ostringstream s;
    s << std::hex << "checksum mismatch (stored 0x" << stored << ", computed 0x" << computed
      << "): the file is corrupt";
    r.fail(crcOffset, "crc32", s.str());
  }
  out = std::move(table);
}

void saveColorTable(const std::string& path, const ColorTable& table) {
  const std::vector<std::uint8_t> bytes = serializeColorTable(table);
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) throw ColorTableError(path + ": cannot open for writing");
  file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!file) throw ColorTableError(path + ": write failed");
}

void loadColorTable(const std::string& path, ColorTable& out) {
  std::string bytes;
  std::string error;
  if (!readFileCapped(path, kMaxColorTableBytes, bytes, error)) throw ColorTableError(error + " (colour table)");
  parseColorTable(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), path, out);
}

}  // namespace trot::vision
