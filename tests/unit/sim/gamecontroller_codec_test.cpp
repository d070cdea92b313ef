// The GameController codec reads the real captured packets and refuses damaged ones.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <vector>

#include "trot/protocol/gamecontroller.hpp"

namespace gc = trot::protocol::gc;

namespace {
std::vector<std::uint8_t> fixture(const std::string& name) {
  std::ifstream in(std::string(TROT_SOURCE_DIR) + "/tests/data/gamecontroller/" + name, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
}  // namespace

TEST(GameControllerCodec, ReadsRealPlayingPacket) {
  const auto bytes = fixture("v15_playing.bin");
  ASSERT_EQ(bytes.size(), gc::kDataSize);
  gc::Data data;
  const auto result = gc::parse(bytes.data(), bytes.size(), data);
  ASSERT_TRUE(result.ok()) << result.message();
  EXPECT_EQ(data.version, 15);
  EXPECT_EQ(data.state, gc::State::Playing);
  EXPECT_EQ(data.secsRemaining, 599);
  EXPECT_EQ(data.kickingTeam, 5);
  EXPECT_EQ(data.playersPerTeam, 6);
  EXPECT_EQ(data.teams[0].teamNumber, 5);
  EXPECT_EQ(data.teams[1].teamNumber, 12);
  EXPECT_EQ(data.teams[0].messageBudget, 1200);
  EXPECT_EQ(data.teams[0].players[0].penalty, 0);
  EXPECT_EQ(data.teams[0].players[6].penalty, static_cast<int>(gc::Penalty::Substitute));
  EXPECT_EQ(data.teamIndex(12), 1);
  EXPECT_EQ(data.teamIndex(7), -1);
}

TEST(GameControllerCodec, ReadsRealInitialPacket) {
  const auto bytes = fixture("v15_initial.bin");
  gc::Data data;
  ASSERT_TRUE(gc::parse(bytes.data(), bytes.size(), data).ok());
  EXPECT_EQ(data.state, gc::State::Initial);
  EXPECT_EQ(data.secsRemaining, 600);
  EXPECT_EQ(gc::stateName(data.state), "initial");
}

TEST(GameControllerCodec, EncodeReproducesRealBytes) {
  for (const char* name : {"v15_initial.bin", "v15_playing.bin"}) {
    const auto bytes = fixture(name);
    gc::Data data;
    ASSERT_TRUE(gc::parse(bytes.data(), bytes.size(), data).ok());
    std::array<std::uint8_t, gc::kDataSize> out{};
    gc::encode(data, out);
    EXPECT_TRUE(std::equal(out.begin(), out.end(), bytes.begin())) << name;
  }
}

TEST(GameControllerCodec, RefusesWrongSizeHeaderVersionState) {
  auto bytes = fixture("v15_playing.bin");
  gc::Data data;
  EXPECT_EQ(gc::parse(bytes.data(), 117, data).error, gc::Error::WrongSize);
  auto longer = bytes;
  longer.push_back(0);
  EXPECT_EQ(gc::parse(longer.data(), longer.size(), data).error, gc::Error::WrongSize);
  auto header = bytes;
  header[2] = 'x';
  EXPECT_EQ(gc::parse(header.data(), header.size(), data).error, gc::Error::WrongHeader);
  auto version = bytes;
  version[4] = 12;
  const auto r = gc::parse(version.data(), version.size(), data);
  EXPECT_EQ(r.error, gc::Error::WrongVersion);
  EXPECT_EQ(r.offset, 4U);
  EXPECT_NE(r.message().find("version"), std::string::npos);
  auto state = bytes;
  state[10] = 9;
  const auto s = gc::parse(state.data(), state.size(), data);
  EXPECT_EQ(s.error, gc::Error::BadValue);
  EXPECT_NE(s.message().find("0..5"), std::string::npos);
}

TEST(GameControllerCodec, ReturnDataRoundTrip) {
  gc::ReturnData in;
  in.playerNum = 3;
  in.teamNum = 12;
  in.fallen = 1;
  in.pose = {1200.5F, -300.0F, 1.5F};
  in.ballAge = 0.25F;
  in.ball = {400.0F, 20.0F};
  std::array<std::uint8_t, gc::kReturnSize> bytes{};
  gc::encodeReturn(in, bytes);
  EXPECT_EQ(bytes[0], 'R');
  EXPECT_EQ(bytes[3], 't');
  EXPECT_EQ(bytes[4], 4);
  gc::ReturnData out;
  ASSERT_TRUE(gc::parseReturn(bytes.data(), bytes.size(), out).ok());
  EXPECT_EQ(out.teamNum, 12);
  EXPECT_FLOAT_EQ(out.pose[0], 1200.5F);
  EXPECT_FLOAT_EQ(out.ball[1], 20.0F);
  bytes[4] = 3;
  EXPECT_EQ(gc::parseReturn(bytes.data(), bytes.size(), out).error, gc::Error::WrongVersion);
}
