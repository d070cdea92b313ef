#pragma once
// Reads UDP datagrams out of a packet capture in the classic pcap format (what tcpdump and
// Wireshark write): little- or big-endian files, microsecond or nanosecond stamps, and the link
// types a robot network gives (Ethernet, Linux cooked capture v1 and v2, BSD loopback, raw IP).
// Frames that are not IPv4/UDP are skipped and counted. Used by tests and tools to play real
// GameController captures through the firmware's receiver.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace trot::protocol::pcap {

struct Datagram {
  double time = 0.0;             // s since the epoch, as the capture stamped it
  std::uint32_t source = 0;      // IPv4, host order
  std::uint32_t destination = 0;
  std::uint16_t sourcePort = 0;
  std::uint16_t destinationPort = 0;
  std::size_t offset = 0;        // of the UDP payload in the capture's bytes
  std::size_t size = 0;          // payload bytes actually captured
};

struct Capture {
  std::uint32_t linkType = 0;
  std::vector<Datagram> datagrams;
  std::size_t skipped = 0;     // frames that are not IPv4/UDP, or fragments
  bool complete = true;        // false: the file ends inside a record
  std::string stopReason;      // why reading stopped early, with the byte offset
};

// Parses `size` bytes; never reads past them. A file that is not a pcap capture, or a link type
// it cannot read, gives complete = false and a stopReason that says which, with no datagrams.
Capture parse(const std::uint8_t* bytes, std::size_t size);

// Reads and parses a whole file; the bytes stay in `bytes` (Datagram::offset points into them).
// Throws std::runtime_error when the file cannot be read.
Capture readFile(const std::string& path, std::vector<std::uint8_t>& bytes);

}  // namespace trot::protocol::pcap
