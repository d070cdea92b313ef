#pragma once
#include <cstddef>
#include <cstdint>

namespace trot {
// CRC-32 (IEEE 802.3, reflected, as zlib). `previous` chains calls over split buffers.
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t previous = 0);
}  // namespace trot
