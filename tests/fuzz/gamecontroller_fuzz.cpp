// Fuzzes the GameController and return-data parsers: any bytes may be refused, never crash, and
// whatever parses must encode back to the same bytes.
#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "trot/protocol/gamecontroller.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace gc = trot::protocol::gc;
  gc::Data packet;
  if (gc::parse(data, size, packet).ok()) {
    std::array<std::uint8_t, gc::kDataSize> again{};
    gc::encode(packet, again);
    if (std::memcmp(again.data(), data, gc::kDataSize) != 0) std::abort();
  }
  gc::ReturnData back;
  (void)gc::parseReturn(data, size, back);
  return 0;
}
