// The rules around the GameController, on the real GameController's bytes: which goal a team
// defends in both halves of a whole captured game, the message budget, substitutes, and the
// whistle in Set.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <vector>

#include "../../../firmware/src/gamecontroller/receiver.hpp"
#include "trot/firmware/config_schema.hpp"
#include "trot/protocol/gamecontroller.hpp"
#include "trot/protocol/pcap.hpp"
#include "trot/representations/audio.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/network.hpp"
#include "trot/worldmodel/message_pacer.hpp"

namespace gc = trot::protocol::gc;
using namespace trot;

namespace {
std::string fixturePath(const std::string& name) {
  return std::string(TROT_SOURCE_DIR) + "/tests/data/gamecontroller/" + name;
}
std::vector<std::uint8_t> fixture(const std::string& name) {
  std::ifstream in(fixturePath(name), std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class NullClock final : public hal::Clock {
 public:
  hal::TimeNs now() const override { return 0; }
  hal::TimeNs costNow() const override { return 0; }
};

// The receiver alone, fed packets (and a whistle detector's output) cycle by cycle.
struct Receiver {
  ConfigSchema schema = firmware::makeConfigSchema();
  Config config{schema};
  std::unique_ptr<Pipeline> pipeline;
  NullClock clock;
  explicit Receiver(int team, int player = 1, const std::vector<std::string>& overrides = {}) {
    for (const auto& o : overrides) config.applyOverride(o);
    ModuleEnvironment env{config, 1, team, player, {}};
    std::vector<ModuleEntry> modules;
    modules.push_back({firmware::makeGameControllerReceiver(env), 0});
    Declarations inputs;
    inputs.writes<FrameInfo>()
        .writes<NetworkInbox>()
        .writes<RobotIdentity>()
        .writes<ButtonInput>()
        .writes<WhistleState>();
    pipeline = std::make_unique<Pipeline>("test", std::move(modules), inputs, 40 * hal::kNsPerMs);
    pipeline->start();
    pipeline->blackboard().get<RobotIdentity>().team = static_cast<std::uint8_t>(team);
    pipeline->blackboard().get<RobotIdentity>().player = static_cast<std::uint8_t>(player);
  }
  const GameState& cycle(double timeS, const std::uint8_t* packet = nullptr, std::size_t size = 0,
                         std::uint32_t from = 0x0A000001U) {
    auto& bb = pipeline->blackboard();
    bb.get<FrameInfo>().time = static_cast<hal::TimeNs>(timeS * 1e9);
    auto& inbox = bb.get<NetworkInbox>();
    inbox.pool.clear();
    if (packet != nullptr) inbox.pool.add(gc::kDataPort, packet, size, false, from);
    pipeline->run(0, clock);
    bb.get<WhistleState>().heard = false;
    return bb.get<GameState>();
  }
  const GameState& cycle(double timeS, const std::vector<std::uint8_t>& packet) {
    return cycle(timeS, packet.data(), packet.size());
  }
  void whistle(double onsetS) {
    auto& w = pipeline->blackboard().get<WhistleState>();
    w.heard = true;
    w.lastOnset = static_cast<hal::TimeNs>(onsetS * 1e9);
  }
};

struct SideSeen {
  bool firstHalfSeen = false, secondHalfSeen = false;
  float firstHalf = 0.0F, secondHalf = 0.0F;
  bool consistent = true;
};

SideSeen replayGame(int team) {
  std::vector<std::uint8_t> bytes;
  const auto capture = protocol::pcap::readFile(fixturePath("game1_gc.pcap"), bytes);
  Receiver r(team, 2);
  SideSeen seen;
  const double t0 = capture.datagrams.front().time;
  for (const auto& d : capture.datagrams) {
    const GameState& g = r.cycle(d.time - t0, bytes.data() + d.offset, d.size);
    float& side = g.firstHalf ? seen.firstHalf : seen.secondHalf;
    bool& any = g.firstHalf ? seen.firstHalfSeen : seen.secondHalfSeen;
    if (any && side != g.ownGoalSign) seen.consistent = false;
    side = g.ownGoalSign;
    any = true;
  }
  return seen;
}
}  // namespace

TEST(RealGame, EachTeamDefendsOneGoalPerHalfAndChangesEndsAtHalfTime) {
  // Team 4 is listed first in the first half (the venue: the first-listed team defends the
  // sky-blue goal at -x); at half time the GameController lists it second and it defends +x.
  const SideSeen four = replayGame(4);
  const SideSeen zero = replayGame(0);
  ASSERT_TRUE(four.firstHalfSeen && four.secondHalfSeen && four.consistent);
  ASSERT_TRUE(zero.firstHalfSeen && zero.secondHalfSeen && zero.consistent);
  EXPECT_EQ(four.firstHalf, -1.0F);
  EXPECT_EQ(four.secondHalf, 1.0F);
  EXPECT_EQ(zero.firstHalf, 1.0F);
  EXPECT_EQ(zero.secondHalf, -1.0F);
}

TEST(RealGame, TheVenueSettingAndTheColourRuleDecideTheSideWhereTheyAreChosen) {
  Receiver yellow(4, 1, {"gamecontroller.first_listed_goal=yellow"});
  EXPECT_EQ(yellow.cycle(0.0, fixture("v15_half1_ready.bin")).ownGoalSign, 1.0F);
  EXPECT_EQ(yellow.cycle(1.0, fixture("v15_half2_playing.bin")).ownGoalSign, -1.0F);
  // The Four-Legged League's rule: by colour, the same goal in both halves.
  Receiver colour(0, 1, {"gamecontroller.side_rule=colour"});
  EXPECT_EQ(colour.cycle(0.0, fixture("v15_half1_ready.bin")).ownGoalSign, 1.0F);  // red
  EXPECT_EQ(colour.cycle(1.0, fixture("v15_half2_playing.bin")).ownGoalSign, 1.0F);
}

// The receiver obeys one GameController at a time: another address is heard once the first
// has been silent for gamecontroller.timeout_s (5 s).
TEST(RealGame, ReturnDataGoesBackToTheAddressThePacketsCameFrom) {
  Receiver r(4);
  EXPECT_EQ(r.cycle(0.0, fixture("v15_half1_ready.bin").data(), 118, 0x0A000001U).lastPacketSource, 0x0A000001U);
  EXPECT_EQ(r.cycle(0.5, fixture("v15_half1_ready.bin").data(), 118, 0x0A00000AU).lastPacketSource, 0x0A000001U);
  EXPECT_EQ(r.cycle(5.5, fixture("v15_half1_ready.bin").data(), 118, 0x0A00000AU).lastPacketSource, 0x0A00000AU);
}

TEST(RealGame, ASubstituteStaysOutOfPlayAndAPenalisedPlayerIsNamed) {
  const auto packet = fixture("v15_half1_playing_penalised.bin");
  Receiver pushing(4, 2);
  const GameState& p = pushing.cycle(0.0, packet);
  EXPECT_TRUE(p.penalized);
  EXPECT_FALSE(p.substitute);
  EXPECT_EQ(gc::penaltyName(p.penalty), "player_pushing");
  Receiver sixth(4, 6);
  const GameState& s = sixth.cycle(0.0, packet);
  EXPECT_TRUE(s.penalized);
  EXPECT_TRUE(s.substitute);
  EXPECT_EQ(s.playersOnTeam, 5);  // six listed, the sixth a substitute
  EXPECT_EQ(gc::penaltyName(10), "player_stance");
}

TEST(RealGame, TheShrinkingBudgetSlowsTheMessagesAndASpentOneStopsThem) {
  worldmodel::PacerSettings settings;
  auto inputFrom = [](const GameState& g) {
    worldmodel::PacerInput in;
    in.fromGameController = g.fromGameController;
    in.countedState = true;
    in.firstHalf = g.firstHalf;
    in.secsRemaining = g.secsRemaining;
    in.budgetLeft = g.messageBudget;
    in.robots = 4;
    return in;
  };
  Receiver full(4);
  Receiver shrinking(4);
  Receiver spent(4);
  const auto a = inputFrom(full.cycle(0.0, fixture("v15_half1_ready.bin")));
  const auto b = inputFrom(shrinking.cycle(0.0, fixture("v15_budget_shrinking.bin")));
  const auto c = inputFrom(spent.cycle(0.0, fixture("v15_budget_exhausted.bin")));
  EXPECT_EQ(a.budgetLeft, 1200);
  EXPECT_LT(b.budgetLeft, 950);
  EXPECT_EQ(c.budgetLeft, 0);
  worldmodel::MessagePacer pacer(settings);
  // A whole game's budget over two halves with four robots: one message every 4-5 s each.
  const double fullGame = pacer.plannedInterval(a);
  EXPECT_GT(fullGame, 4.0);
  EXPECT_LT(fullGame, 5.5);
  EXPECT_GT(pacer.plannedInterval(b), fullGame * (1200.0 - 60) / (950.0 - 60) * 0.99);  // 5 % of 1,200 kept back
  EXPECT_TRUE(std::isinf(pacer.plannedInterval(c)));
  worldmodel::MessagePacer stopped(settings);
  auto urgent = c;
  urgent.event = true;
  for (int t = 0; t < 100; ++t) EXPECT_FALSE(stopped.due(static_cast<hal::TimeNs>(t) * 100 * hal::kNsPerMs, urgent));
}

TEST(RealGame, PacedMessagesStayWithinTheBudgetOverAWholeGame) {
  // Four robots over two 10-minute halves and the stoppages, with an event every 2 s each.
  worldmodel::PacerSettings settings;
  std::array<worldmodel::MessagePacer, 4> robots{worldmodel::MessagePacer(settings), worldmodel::MessagePacer(settings),
                                                 worldmodel::MessagePacer(settings),
                                                 worldmodel::MessagePacer(settings)};
  int budget = 1200;
  const double counted = 2 * 600.0 * settings.stoppageFactor;
  const double playPerCounted = 1.0 / settings.stoppageFactor;
  for (double t = 0.0; t < counted; t += 0.04) {
    const double play = t * playPerCounted;
    worldmodel::PacerInput in;
    in.fromGameController = true;
    in.countedState = true;
    in.firstHalf = play < 600.0;
    in.secsRemaining = in.firstHalf ? 600.0 - play : 1200.0 - play;
    in.robots = 4;
    in.event = std::fmod(t, 2.0) < 0.04;
    for (auto& r : robots) {
      in.budgetLeft = budget;
      if (r.due(static_cast<hal::TimeNs>(t * 1e9), in)) {
        r.sent(static_cast<hal::TimeNs>(t * 1e9));
        --budget;
      }
    }
  }
  EXPECT_GE(budget, 0);
  EXPECT_LT(budget, 200);  // the budget is used, not hoarded
}

TEST(RealGame, TheWhistleStartsPlayInSetAndAnUnconfirmedOneIsTakenBack) {
  const auto set = fixture("v15_half1_ready.bin");  // turned into Set below
  std::vector<std::uint8_t> setPacket = set;
  setPacket[10] = static_cast<std::uint8_t>(gc::State::Set);
  std::vector<std::uint8_t> playing = setPacket;
  playing[10] = static_cast<std::uint8_t>(gc::State::Playing);

  Receiver r(4);
  EXPECT_EQ(r.cycle(0.0, setPacket).state, GamePhaseState::Set);
  r.whistle(0.9);
  const GameState& started = r.cycle(1.0);
  EXPECT_EQ(started.state, GamePhaseState::Playing);
  EXPECT_TRUE(started.playingOnWhistle);
  // The GameController keeps sending Set for 15 s and then confirms with Playing.
  for (double t = 1.5; t < 16.0; t += 0.5) EXPECT_EQ(r.cycle(t, setPacket).state, GamePhaseState::Playing) << t;
  const GameState& confirmed = r.cycle(16.0, playing);
  EXPECT_EQ(confirmed.state, GamePhaseState::Playing);
  EXPECT_FALSE(confirmed.playingOnWhistle);

  Receiver falseStart(4);
  falseStart.cycle(0.0, setPacket);
  falseStart.whistle(0.5);  // the next field's whistle
  EXPECT_EQ(falseStart.cycle(0.6).state, GamePhaseState::Playing);
  double t = 0.6;
  for (; t < 30.0 && falseStart.cycle(t, setPacket).state == GamePhaseState::Playing; t += 0.5) {
  }
  EXPECT_NEAR(t, 0.5 + 18.0, 0.6);  // gamecontroller.whistle_confirm_s after the whistle: back to Set
  EXPECT_EQ(falseStart.cycle(t + 0.5, setPacket).state, GamePhaseState::Set);

  Receiver deaf(4, 1, {"gamecontroller.start_on_whistle=false"});
  deaf.cycle(0.0, setPacket);
  deaf.whistle(0.5);
  EXPECT_EQ(deaf.cycle(0.6).state, GamePhaseState::Set);
}
