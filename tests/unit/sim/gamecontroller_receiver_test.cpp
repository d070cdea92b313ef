// The receiver obeys valid packets for our team only, counts the rest, and falls back to the
// chest button after silence.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <vector>

#include "../../../firmware/src/gamecontroller/receiver.hpp"
#include "trot/firmware/config_schema.hpp"
#include "trot/protocol/gamecontroller.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/network.hpp"

namespace gc = trot::protocol::gc;
using namespace trot;

namespace {
std::vector<std::uint8_t> fixture(const std::string& name) {
  std::ifstream in(std::string(TROT_SOURCE_DIR) + "/tests/data/gamecontroller/" + name, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class NullClock final : public hal::Clock {
 public:
  hal::TimeNs now() const override { return 0; }
  hal::TimeNs costNow() const override { return 0; }
};

struct Harness {
  ConfigSchema schema = firmware::makeConfigSchema();
  Config config{schema};
  std::unique_ptr<Pipeline> pipeline;
  NullClock clock;
  explicit Harness(int team, int player = 1) {
    config.applyOverride("gamecontroller.timeout_s=2");
    ModuleEnvironment env{config, 1, team, player, {}};
    std::vector<ModuleEntry> modules;
    modules.push_back({firmware::makeGameControllerReceiver(env), 0});
    Declarations inputs;
    inputs.writes<FrameInfo>().writes<NetworkInbox>().writes<RobotIdentity>().writes<ButtonInput>();
    pipeline = std::make_unique<Pipeline>("test", std::move(modules), inputs, 40 * hal::kNsPerMs);
    pipeline->start();
    pipeline->blackboard().get<RobotIdentity>().team = static_cast<std::uint8_t>(team);
    pipeline->blackboard().get<RobotIdentity>().player = static_cast<std::uint8_t>(player);
  }
  const GameState& cycle(double timeS, const std::vector<std::vector<std::uint8_t>>& packets, bool chest = false,
                         std::uint16_t port = 3838, std::uint32_t from = 0) {
    auto& bb = pipeline->blackboard();
    bb.get<FrameInfo>().time = static_cast<hal::TimeNs>(timeS * 1e9);
    auto& inbox = bb.get<NetworkInbox>();
    inbox.pool.clear();
    for (const auto& p : packets) inbox.pool.add(port, p.data(), p.size(), false, from);
    bb.get<ButtonInput>().pressed[static_cast<std::size_t>(hal::Button::Chest)] = chest;
    pipeline->run(0, clock);
    return bb.get<GameState>();
  }
};
}  // namespace

TEST(GameControllerReceiver, ObeysRealPacketForOurTeam) {
  Harness h(12, 2);
  const auto& game = h.cycle(0.04, {fixture("v15_playing.bin")});
  EXPECT_EQ(game.state, GamePhaseState::Playing);
  EXPECT_TRUE(game.fromGameController);
  EXPECT_FALSE(game.ourKickOff);  // team 5 kicks off
  EXPECT_EQ(game.secsRemaining, 599);
  EXPECT_EQ(game.ourColour, 2);
  EXPECT_EQ(game.packetsAccepted, 1U);
  EXPECT_EQ(game.packetsDropped, 0U);
}

TEST(GameControllerReceiver, DropsAndCountsBadPackets) {
  Harness h(5);
  auto good = fixture("v15_playing.bin");
  auto header = good;
  header[0] = 'X';
  auto version = good;
  version[4] = 14;
  auto shortPacket = good;
  shortPacket.resize(100);
  const auto& game = h.cycle(0.04, {header, version, shortPacket});
  EXPECT_EQ(game.packetsDropped, 3U);
  EXPECT_EQ(game.packetsAccepted, 0U);
  EXPECT_EQ(game.state, GamePhaseState::Initial);
  EXPECT_FALSE(game.fromGameController);
  const std::string stats = h.pipeline->find("GameControllerReceiver")->statsJson();
  EXPECT_NE(stats.find("\"wrong_header\":1"), std::string::npos) << stats;
  EXPECT_NE(stats.find("\"wrong_version\":1"), std::string::npos) << stats;
  EXPECT_NE(stats.find("\"wrong_size\":1"), std::string::npos) << stats;
}

TEST(GameControllerReceiver, IgnoresOtherTeamsAndOtherPorts) {
  Harness h(7);
  const auto& game = h.cycle(0.04, {fixture("v15_playing.bin")});
  EXPECT_EQ(game.packetsDropped, 1U);
  EXPECT_EQ(game.state, GamePhaseState::Initial);
  Harness other(5);
  const auto& untouched = other.cycle(0.04, {fixture("v15_playing.bin")}, false, 10005);
  EXPECT_EQ(untouched.packetsAccepted + untouched.packetsDropped, 0U);
}

TEST(GameControllerReceiver, FallsBackToButtonsAfterSilence) {
  Harness h(5);
  EXPECT_TRUE(h.cycle(0.0, {fixture("v15_initial.bin")}).fromGameController);
  // While the GameController is heard, the chest button is ignored.
  EXPECT_EQ(h.cycle(1.0, {}, true).state, GamePhaseState::Initial);
  h.cycle(1.5, {}, false);
  const auto& silent = h.cycle(2.5, {}, false);
  EXPECT_FALSE(silent.fromGameController);
  EXPECT_EQ(h.cycle(2.6, {}, true).state, GamePhaseState::Playing);
  EXPECT_FALSE(h.cycle(2.7, {}, true).penalized);  // held, not a new press
  h.cycle(2.8, {}, false);
  EXPECT_TRUE(h.cycle(2.9, {}, true).penalized);
  const std::string stats = h.pipeline->find("GameControllerReceiver")->statsJson();
  EXPECT_NE(stats.find("\"timeouts\":1"), std::string::npos) << stats;
}

// A spoofed packet from another address, or an older one from the GameController's own, once
// penalised a robot: the receiver obeys the source of the first valid packets, numbered onwards.
TEST(GameControllerReceiver, ObeysOnlyTheFirstSourceAndNoOlderPackets) {
  Harness h(5);
  const auto playing = fixture("v15_playing.bin");  // packet number 0x13
  const auto initial = fixture("v15_initial.bin");  // 0x07: older
  ASSERT_EQ(playing[5], 0x13);
  ASSERT_EQ(initial[5], 0x07);
  constexpr std::uint32_t kReal = 0x0A000001U;
  constexpr std::uint32_t kSpoof = 0x7F000002U;
  EXPECT_EQ(h.cycle(0.0, {playing}, false, 3838, kReal).state, GamePhaseState::Playing);
  EXPECT_EQ(h.cycle(0.5, {initial}, false, 3838, kSpoof).state, GamePhaseState::Playing);
  EXPECT_EQ(h.cycle(1.0, {initial}, false, 3838, kReal).state, GamePhaseState::Playing);
  auto later = initial;
  later[5] = 0x14;
  EXPECT_EQ(h.cycle(1.5, {later}, false, 3838, kReal).state, GamePhaseState::Initial);
  const std::string stats = h.pipeline->find("GameControllerReceiver")->statsJson();
  EXPECT_NE(stats.find("\"other_source\":1"), std::string::npos) << stats;
  EXPECT_NE(stats.find("\"stale\":1"), std::string::npos) << stats;
  // Silence past the timeout (2 s) ends the lock: the next GameController heard is obeyed.
  EXPECT_FALSE(h.cycle(4.0, {}).fromGameController);
  EXPECT_EQ(h.cycle(4.1, {playing}, false, 3838, kSpoof).state, GamePhaseState::Playing);
  // A restarted GameController (a number far behind) is obeyed at once.
  auto restarted = initial;
  restarted[5] = 0xE0;
  EXPECT_EQ(h.cycle(4.6, {restarted}, false, 3838, kSpoof).state, GamePhaseState::Initial);
}
