#pragma once
// Datagrams in and out of cognition. The bytes of all packets of a cycle share one fixed pool so
// the log stores only what arrived.
#include <cstdint>

#include "trot/framework/fields.hpp"
#include "trot/framework/fixed_vector.hpp"
#include "trot/framework/representation.hpp"

namespace trot {

struct PacketRef {
  std::uint16_t port = 0;
  std::uint16_t offset = 0;
  std::uint16_t size = 0;
  bool truncated = false;
  // The other end (IPv4, host order): the sender of a received packet; the destination of one to
  // send, where 0 means the team's address.
  std::uint32_t peer = 0;
  TROT_FIELDS(port, offset, size, truncated, peer)
};

template <std::size_t Packets, std::size_t Bytes>
struct PacketPool {
  FixedVector<PacketRef, Packets> packets;
  FixedVector<std::uint8_t, Bytes> bytes;
  bool add(std::uint16_t port, const std::uint8_t* data, std::size_t size, bool truncated = false, std::uint32_t peer = 0) {
    if (packets.full() || bytes.size() + size > Bytes) return false;
    PacketRef ref{port, static_cast<std::uint16_t>(bytes.size()), static_cast<std::uint16_t>(size), truncated, peer};
    for (std::size_t i = 0; i < size; ++i) bytes.push_back(data[i]);
    return packets.push_back(ref);
  }
  const std::uint8_t* data(const PacketRef& ref) const { return bytes.begin() + ref.offset; }
  void clear() {
    packets.clear();
    bytes.clear();
  }
  TROT_FIELDS(packets, bytes)
};

struct NetworkInbox {
  TROT_REPRESENTATION(NetworkInbox);
  PacketPool<16, 4096> pool;
  std::uint32_t overflowed = 0;  // datagrams that did not fit this cycle
  TROT_FIELDS(pool, overflowed)
};

struct NetworkOutbox {
  TROT_REPRESENTATION(NetworkOutbox);
  PacketPool<4, 1024> pool;
  TROT_FIELDS(pool)
};

// GameController return data (32 bytes to the return port), kept apart from the team's outbox
// so that each has one writer.
struct GameControllerReturn {
  TROT_REPRESENTATION(GameControllerReturn);
  PacketPool<1, 64> pool;
  std::uint32_t sent = 0;
  TROT_FIELDS(pool, sent)
};

}  // namespace trot
