// Fuzzes the pcap reader: any bytes may be refused, never crash or read past the buffer, and every
// datagram it reports lies inside the bytes it was given.
#include <cstdint>
#include <cstdlib>

#include "trot/protocol/pcap.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto capture = trot::protocol::pcap::parse(data, size);
  for (const auto& d : capture.datagrams) {
    if (d.offset > size || d.size > size - d.offset) std::abort();
  }
  if (!capture.complete && capture.stopReason.empty()) std::abort();
  return 0;
}
