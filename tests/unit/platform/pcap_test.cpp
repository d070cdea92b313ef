// The pcap reader on the real GameController capture and on hand-made captures of the other
// layouts: every datagram found, in order, with its addresses; a cut or foreign file refused
// with the offset where reading stopped.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "trot/protocol/gamecontroller.hpp"
#include "trot/protocol/pcap.hpp"

namespace {
namespace pcap = trot::protocol::pcap;
namespace gc = trot::protocol::gc;

std::string fixture(const std::string& name) { return std::string(TROT_SOURCE_DIR) + "/tests/data/gamecontroller/" + name; }

// One IPv4/UDP datagram behind a link header, as bytes of a pcap record body.
std::vector<std::uint8_t> udpFrame(const std::vector<std::uint8_t>& link, const std::string& payload) {
  std::vector<std::uint8_t> f = link;
  const auto udpLength = static_cast<std::uint16_t>(8 + payload.size());
  const auto ipLength = static_cast<std::uint16_t>(20 + udpLength);
  const std::vector<std::uint8_t> ip = {0x45, 0, static_cast<std::uint8_t>(ipLength >> 8), static_cast<std::uint8_t>(ipLength),
                                        0, 0, 0x40, 0, 64, 17, 0, 0, 10, 0, 3, 7, 10, 0, 255, 255};
  f.insert(f.end(), ip.begin(), ip.end());
  const std::vector<std::uint8_t> udp = {0x27, 0x10, 0x27, 0x13, static_cast<std::uint8_t>(udpLength >> 8),
                                         static_cast<std::uint8_t>(udpLength), 0, 0};  // 10000 -> 10003
  f.insert(f.end(), udp.begin(), udp.end());
  f.insert(f.end(), payload.begin(), payload.end());
  return f;
}

void put32(std::vector<std::uint8_t>& out, std::uint32_t v, bool bigEndian) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (bigEndian ? 24 - 8 * i : 8 * i)));
}

std::vector<std::uint8_t> capture(std::uint32_t magic, std::uint32_t link, bool bigEndian,
                                  const std::vector<std::vector<std::uint8_t>>& frames) {
  std::vector<std::uint8_t> out;
  put32(out, magic, bigEndian);
  put32(out, bigEndian ? 0x00020004U : 0x00040002U, bigEndian);  // version 2.4 (two 16-bit fields)
  put32(out, 0, bigEndian);
  put32(out, 0, bigEndian);
  put32(out, 65535, bigEndian);
  put32(out, link, bigEndian);
  std::uint32_t second = 100;
  for (const auto& frame : frames) {
    put32(out, second++, bigEndian);
    put32(out, 250, bigEndian);
    put32(out, static_cast<std::uint32_t>(frame.size()), bigEndian);
    put32(out, static_cast<std::uint32_t>(frame.size()), bigEndian);
    out.insert(out.end(), frame.begin(), frame.end());
  }
  return out;
}

TEST(Pcap, TheRealGameCaptureGivesEveryGameControllerPacket) {
  std::vector<std::uint8_t> bytes;
  const auto c = pcap::readFile(fixture("game1_gc.pcap"), bytes);
  ASSERT_TRUE(c.complete) << c.stopReason;
  EXPECT_EQ(c.linkType, 1U);
  ASSERT_EQ(c.datagrams.size(), 1828U);
  EXPECT_EQ(c.skipped, 0U);
  // The game itself comes from 127.0.0.1 as version-15 data; after it the capture holds the
  // GameController's "RGTD" packets from the robot network, which are not for robots: refused.
  double previous = 0.0;
  std::size_t game = 0, refused = 0;
  for (const auto& d : c.datagrams) {
    EXPECT_EQ(d.destinationPort, gc::kDataPort);
    EXPECT_GE(d.time, previous);
    previous = d.time;
    gc::Data data;
    const gc::ParseResult result = gc::parse(bytes.data() + d.offset, d.size, data);
    if (d.source == 0x7F000001U) {
      EXPECT_TRUE(result.ok()) << result.message();
      ++game;
    } else {
      EXPECT_EQ(d.source, 0x0A000001U);  // 10.0.0.1
      EXPECT_EQ(result.error, gc::Error::WrongHeader);
      ++refused;
    }
  }
  EXPECT_EQ(game, 705U);
  EXPECT_EQ(refused, 1123U);
}

TEST(Pcap, BigEndianNanosecondLinuxCookedAndMicrosecondEthernetWithVlanAreRead) {
  const std::vector<std::uint8_t> sll = {0, 1, 0, 1, 0, 6, 1, 2, 3, 4, 5, 6, 0, 0, 0x08, 0x00};
  const auto be = capture(0xA1B23C4DU, 113, true, {udpFrame(sll, "team"), udpFrame(sll, "mates")});
  const auto a = pcap::parse(be.data(), be.size());
  ASSERT_TRUE(a.complete) << a.stopReason;
  ASSERT_EQ(a.datagrams.size(), 2U);
  EXPECT_DOUBLE_EQ(a.datagrams[0].time, 100.00000025);
  EXPECT_EQ(a.datagrams[1].source, 0x0A000307U);
  EXPECT_EQ(a.datagrams[1].destination, 0x0A00FFFFU);
  EXPECT_EQ(a.datagrams[1].destinationPort, 10003);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(be.data() + a.datagrams[1].offset), a.datagrams[1].size), "mates");

  const std::vector<std::uint8_t> vlan = {1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 0x81, 0x00, 0, 5, 0x08, 0x00};
  const std::vector<std::uint8_t> arp = {1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 0x08, 0x06, 0, 1};
  const auto le = capture(0xA1B2C3D4U, 1, false, {arp, udpFrame(vlan, "x")});
  const auto b = pcap::parse(le.data(), le.size());
  ASSERT_TRUE(b.complete);
  EXPECT_EQ(b.skipped, 1U);  // the ARP frame
  ASSERT_EQ(b.datagrams.size(), 1U);
  EXPECT_DOUBLE_EQ(b.datagrams[0].time, 101.00025);
}

TEST(Pcap, ACutFileKeepsWhatCameBeforeAndSaysWhere) {
  const auto whole = capture(0xA1B2C3D4U, 101, false, {udpFrame({}, "one"), udpFrame({}, "two")});
  const std::vector<std::uint8_t> cut(whole.begin(), whole.end() - 5);
  const auto c = pcap::parse(cut.data(), cut.size());
  EXPECT_FALSE(c.complete);
  EXPECT_EQ(c.datagrams.size(), 1U);
  EXPECT_NE(c.stopReason.find("runs past the end of the file"), std::string::npos) << c.stopReason;
  EXPECT_NE(c.stopReason.find("offset 71"), std::string::npos) << c.stopReason;
}

TEST(Pcap, ForeignFilesAreRefusedWithTheReason) {
  const std::vector<std::uint8_t> pcapng = {0x0A, 0x0D, 0x0D, 0x0A, 0, 0, 0, 28, 0x1A, 0x2B, 0x3C, 0x4D,
                                            0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const auto a = pcap::parse(pcapng.data(), pcapng.size());
  EXPECT_FALSE(a.complete);
  EXPECT_NE(a.stopReason.find("not a pcap capture"), std::string::npos) << a.stopReason;
  const auto usb = capture(0xA1B2C3D4U, 189, false, {});
  const auto b = pcap::parse(usb.data(), usb.size());
  EXPECT_NE(b.stopReason.find("link type 189"), std::string::npos) << b.stopReason;
  EXPECT_FALSE(pcap::parse(usb.data(), 10).complete);
}
}  // namespace
