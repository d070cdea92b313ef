#include "trot/protocol/pcap.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace trot::protocol::pcap {
namespace {

constexpr std::size_t kFileHeaderSize = 24;
constexpr std::size_t kRecordHeaderSize = 16;
constexpr std::uint32_t kLinkNull = 0;
constexpr std::uint32_t kLinkEthernet = 1;
constexpr std::uint32_t kLinkRaw = 101;
constexpr std::uint32_t kLinkLinuxSll = 113;
constexpr std::uint32_t kLinkLinuxSll2 = 276;
constexpr std::uint16_t kEtherTypeIpv4 = 0x0800;
constexpr std::uint16_t kEtherTypeVlan = 0x8100;
constexpr std::uint8_t kProtocolUdp = 17;

std::uint32_t read32(const std::uint8_t* p, bool swapped) {
  const std::uint32_t le = std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
                           std::uint32_t{p[3]} << 24;
  return swapped ? __builtin_bswap32(le) : le;
}
std::uint16_t be16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] << 8 | p[1]); }
std::uint32_t be32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | std::uint32_t{p[3]};
}

// Where the IPv4 header starts in a frame of `link` type, or -1 for frames that carry no IPv4.
long ipv4Offset(std::uint32_t link, const std::uint8_t* frame, std::size_t size) {
  switch (link) {
    case kLinkEthernet: {
      std::size_t at = 12;
      if (size < at + 2) return -1;
      std::uint16_t type = be16(frame + at);
      if (type == kEtherTypeVlan) {
        at += 4;
        if (size < at + 2) return -1;
        type = be16(frame + at);
      }
      return type == kEtherTypeIpv4 ? static_cast<long>(at + 2) : -1;
    }
    case kLinkLinuxSll:
      return size >= 16 && be16(frame + 14) == kEtherTypeIpv4 ? 16 : -1;
    case kLinkLinuxSll2:
      return size >= 20 && be16(frame) == kEtherTypeIpv4 ? 20 : -1;
    case kLinkNull:  // a 4-byte address family in the capturing host's order; IPv4 is 2
      return size >= 4 && (frame[0] == 2 || frame[3] == 2) ? 4 : -1;
    case kLinkRaw:
      return 0;
    default:
      return -1;
  }
}

bool knownLink(std::uint32_t link) {
  return link == kLinkNull || link == kLinkEthernet || link == kLinkRaw || link == kLinkLinuxSll || link == kLinkLinuxSll2;
}

// The UDP payload of one captured frame; false when the frame is not a whole IPv4/UDP datagram.
bool udpPayload(std::uint32_t link, const std::uint8_t* frame, std::size_t size, Datagram& out) {
  const long ipAt = ipv4Offset(link, frame, size);
  if (ipAt < 0) return false;
  const auto ip = static_cast<std::size_t>(ipAt);
  if (size < ip + 20 || (frame[ip] >> 4) != 4) return false;
  const std::size_t ipHeader = std::size_t{frame[ip] & 0x0FU} * 4;
  const bool fragment = (be16(frame + ip + 6) & 0x3FFFU) != 0;  // more fragments, or an offset
  if (ipHeader < 20 || fragment || frame[ip + 9] != kProtocolUdp || size < ip + ipHeader + 8) return false;
  const std::size_t udp = ip + ipHeader;
  const std::size_t udpLength = be16(frame + udp + 4);
  if (udpLength < 8) return false;
  out.source = be32(frame + ip + 12);
  out.destination = be32(frame + ip + 16);
  out.sourcePort = be16(frame + udp);
  out.destinationPort = be16(frame + udp + 2);
  out.offset = udp + 8;
  out.size = std::min(udpLength - 8, size - (udp + 8));  // a short snap length cuts the payload
  return true;
}

}  // namespace

Capture parse(const std::uint8_t* bytes, std::size_t size) {
  Capture capture;
  if (size < kFileHeaderSize) {
    capture.complete = false;
    capture.stopReason = "offset 0: " + std::to_string(size) + " bytes, shorter than a pcap file header (24)";
    return capture;
  }
  const std::uint32_t magic = read32(bytes, false);
  bool swapped = false;
  bool nanoseconds = false;
  switch (magic) {
    case 0xA1B2C3D4U: break;
    case 0xD4C3B2A1U: swapped = true; break;
    case 0xA1B23C4DU: nanoseconds = true; break;
    case 0x4D3CB2A1U: swapped = nanoseconds = true; break;
    default:
      capture.complete = false;
      capture.stopReason = "offset 0: not a pcap capture (magic " + std::to_string(magic) +
                           "; pcapng files must be converted, e.g. with editcap -F pcap)";
      return capture;
  }
  capture.linkType = read32(bytes + 20, swapped) & 0x0FFFFFFFU;
  if (!knownLink(capture.linkType)) {
    capture.complete = false;
    capture.stopReason = "offset 20: link type " + std::to_string(capture.linkType) +
                         " is not one this reader knows (Ethernet 1, raw IP 101, Linux cooked 113 and 276, loopback 0)";
    return capture;
  }
  std::size_t at = kFileHeaderSize;
  while (at < size) {
    if (size - at < kRecordHeaderSize) {
      capture.complete = false;
      capture.stopReason = "offset " + std::to_string(at) + ": the file ends inside a record header";
      break;
    }
    const std::uint32_t seconds = read32(bytes + at, swapped);
    const std::uint32_t fraction = read32(bytes + at + 4, swapped);
    const std::uint32_t captured = read32(bytes + at + 8, swapped);
    if (captured > size - at - kRecordHeaderSize) {
      capture.complete = false;
      capture.stopReason = "offset " + std::to_string(at) + ": a record of " + std::to_string(captured) +
                           " bytes runs past the end of the file";
      break;
    }
    const std::uint8_t* frame = bytes + at + kRecordHeaderSize;
    Datagram datagram;
    if (udpPayload(capture.linkType, frame, captured, datagram)) {
      datagram.time = seconds + fraction * (nanoseconds ? 1e-9 : 1e-6);
      datagram.offset += at + kRecordHeaderSize;
      capture.datagrams.push_back(datagram);
    } else {
      ++capture.skipped;
    }
    at += kRecordHeaderSize + captured;
  }
  return capture;
}

Capture readFile(const std::string& path, std::vector<std::uint8_t>& bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  Capture capture = parse(bytes.data(), bytes.size());
  if (!capture.complete) capture.stopReason = path + ": " + capture.stopReason;
  return capture;
}

}  // namespace trot::protocol::pcap
