#include "receiver.hpp"

#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include "trot/protocol/gamecontroller.hpp"
#include "trot/representations/audio.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/network.hpp"

namespace trot::firmware {
namespace {
namespace gc = protocol::gc;

struct ReceiverSettings {
  std::uint16_t port = gc::kDataPort;
  hal::TimeNs timeout = 0;
  bool sideByColour = false;             // the Four-Legged League's rule instead of the packet's order
  double firstListedOwnGoalSign = -1.0;  // the venue: which goal the team listed first defends
  bool startOnWhistle = true;
  hal::TimeNs whistleConfirm = 0;  // Set this long after the whistle: it was not ours, back to Set
};

ReceiverSettings settingsFrom(const Config& c) {
  ReceiverSettings s;
  s.port = static_cast<std::uint16_t>(c.getInt("network.gamecontroller_port"));
  s.timeout = static_cast<hal::TimeNs>(c.getDouble("gamecontroller.timeout_s") * 1e9);
  s.sideByColour = c.getString("gamecontroller.side_rule") == "colour";
  s.firstListedOwnGoalSign = c.getString("gamecontroller.first_listed_goal") == "yellow" ? 1.0 : -1.0;
  s.startOnWhistle = c.getBool("gamecontroller.start_on_whistle");
  s.whistleConfirm = static_cast<hal::TimeNs>(c.getDouble("gamecontroller.whistle_confirm_s") * 1e9);
  return s;
}

std::string_view stateName(GamePhaseState state) { return gc::stateName(static_cast<gc::State>(state)); }

class GameControllerReceiver final : public Module {
 public:
  explicit GameControllerReceiver(const ModuleEnvironment& env) : settings_(settingsFrom(env.config)) {}
  std::string_view name() const override { return "GameControllerReceiver"; }
  void declare(Declarations& d) const override {
    d.reads<FrameInfo>().reads<NetworkInbox>().reads<RobotIdentity>().reads<ButtonInput>().writes<GameState>();
    d.readsIfWritten<WhistleState>();
  }

  void run(const ModuleContext& context) override {
    const auto& frame = context.read<FrameInfo>();
    auto& game = context.write<GameState>();
    receive(context.read<NetworkInbox>(), context.read<RobotIdentity>(), frame.time, game);
    if (game.fromGameController && frame.time - game.lastPacket > settings_.timeout) {
      // Silence: from now on the buttons decide, starting from what the GameController last said.
      game.fromGameController = false;
      game.playingOnWhistle = false;
      locked_ = false;  // the next GameController heard may be another (a restarted one elsewhere)
      ++timeouts_;
    }
    if (game.fromGameController) followWhistle(context.readIfPresent<WhistleState>(), frame.time, game);
    const bool chest = context.read<ButtonInput>().pressed[static_cast<std::size_t>(hal::Button::Chest)];
    if (!game.fromGameController && chest && !chestWasPressed_) pressChest(game);
    chestWasPressed_ = chest;
    reportChanges(game);
  }

  std::string_view statsKey() const override { return "gamecontroller"; }
  std::string statsJson() const override {
    nlohmann::json j = {{"accepted", accepted_},
                        {"wrong_size", byError_[1]},
                        {"wrong_header", byError_[2]},
                        {"wrong_version", byError_[3]},
                        {"bad_value", byError_[4]},
                        {"wrong_team", wrongTeam_},
                        {"timeouts", timeouts_},
                        {"whistle_starts", whistleStarts_},
                        {"whistle_reverts", whistleReverts_},
                        {"other_source", otherSource_},
                        {"stale", stale_}};
    return j.dump();
  }

 private:
  void receive(const NetworkInbox& inbox, const RobotIdentity& identity, hal::TimeNs now, GameState& game) {
    for (const auto& ref : inbox.pool.packets) {
      if (ref.port != settings_.port) continue;
      if (ref.truncated) {
        drop(game, gc::Error::WrongSize);
        continue;
      }
      const gc::ParseResult result = gc::parse(inbox.pool.data(ref), ref.size, packet_);
      if (!result.ok()) {
        drop(game, result.error);
        continue;
      }
      const int ours = packet_.teamIndex(identity.team);
      if (ours < 0) {
        ++wrongTeam_;
        ++game.packetsDropped;
        continue;
      }
      if (!admit(ref.peer, packet_.packetNumber, now)) {
        ++game.packetsDropped;
        continue;
      }
      accept(game, ours, identity.player, now, ref.peer);
    }
  }

  // The lock: once a valid packet for our team came, only its source is obeyed until it falls
  // silent for the timeout, and from it only packets numbered after the last one (the number is
  // a byte that wraps). A number far behind is a restarted GameController, and so is a run of
  // packets a little behind; one a little behind is stale (a replay, a spoof of the source).
  bool admit(std::uint32_t source, std::uint8_t number, hal::TimeNs now) {
    if (locked_ && now - lockedAt_ > settings_.timeout) locked_ = false;
    if (locked_ && source != lockedSource_) {
      ++otherSource_;
      return false;
    }
    const auto behind = static_cast<std::uint8_t>(lastNumber_ - number);
    if (locked_ && behind > 0 && behind <= kStaleWindow && ++staleRun_ < kRestartRun) {
      ++stale_;
      return false;
    }
    locked_ = true;
    lockedSource_ = source;
    lockedAt_ = now;
    lastNumber_ = number;
    staleRun_ = 0;
    return true;
  }

  void drop(GameState& game, gc::Error error) {
    ++byError_[static_cast<std::size_t>(error)];
    ++game.packetsDropped;
  }

  void accept(GameState& game, int ours, int player, hal::TimeNs now, std::uint32_t source) {
    const auto& us = packet_.teams[static_cast<std::size_t>(ours)];
    const auto& them = packet_.teams[static_cast<std::size_t>(1 - ours)];
    const auto state = static_cast<GamePhaseState>(packet_.state);
    if (state != GamePhaseState::Set) {
      game.playingOnWhistle = false;
      setSince_ = -1;
    } else if (setSince_ < 0) {
      setSince_ = now;
    }
    game.state = game.playingOnWhistle ? GamePhaseState::Playing : state;
    game.firstHalf = packet_.firstHalf != 0;
    game.ourKickOff = packet_.kickingTeam == us.teamNumber;
    game.setPlay = packet_.setPlay;
    game.secsRemaining = packet_.secsRemaining;
    game.secondaryTime = packet_.secondaryTime;
    game.ourScore = us.score;
    game.theirScore = them.score;
    game.ourColour = us.fieldPlayerColour;
    game.teamIndex = static_cast<std::uint8_t>(ours);
    game.ownGoalSign =
        static_cast<float>(settings_.sideByColour ? gc::ownGoalSignByColour(us.fieldPlayerColour)
                                                  : gc::ownGoalSignByIndex(ours, settings_.firstListedOwnGoalSign));
    game.messageBudget = us.messageBudget;
    game.playersOnTeam = playersOnTeam(us);
    if (player >= 1 && static_cast<std::size_t>(player) <= gc::kMaxPlayers) {
      const auto& info = us.players[static_cast<std::size_t>(player - 1)];
      game.penalty = info.penalty;
      game.secsTillUnpenalised = info.secsTillUnpenalised;
      game.penalized = info.penalty != 0;
      game.substitute = info.penalty == static_cast<std::uint8_t>(gc::Penalty::Substitute);
    }
    game.fromGameController = true;
    game.lastPacket = now;
    game.lastPacketSource = source;
    ++game.packetsAccepted;
    ++accepted_;
  }

  std::uint8_t playersOnTeam(const gc::TeamInfo& team) const {
    const std::size_t listed =
        packet_.playersPerTeam == 0 ? gc::kMaxPlayers : std::min<std::size_t>(packet_.playersPerTeam, gc::kMaxPlayers);
    std::uint8_t count = 0;
    for (std::size_t p = 0; p < listed; ++p) {
      const auto penalty = static_cast<gc::Penalty>(team.players[p].penalty);
      if (penalty != gc::Penalty::Substitute && penalty != gc::Penalty::RequestForPickup) ++count;
    }
    return count;
  }

  // In Set the robot starts on the referee's whistle, heard after Set began; when the
  // GameController still says Set `whistleConfirm` after it, the whistle was not ours (the next
  // field's, or noise) and the robot goes back to Set, as the rules want.
  void followWhistle(const WhistleState* whistle, hal::TimeNs now, GameState& game) {
    if (setSince_ < 0) return;
    if (game.playingOnWhistle) {
      if (now - game.whistleHeard <= settings_.whistleConfirm) return;
      game.playingOnWhistle = false;
      game.state = GamePhaseState::Set;
      ++whistleReverts_;
      spdlog::warn("game: still set {:.1f} s after the whistle; it was not ours, back to set",
                   static_cast<double>(now - game.whistleHeard) * 1e-9);
      return;
    }
    if (!settings_.startOnWhistle || whistle == nullptr || !whistle->heard || game.penalized) return;
    if (whistle->lastOnset < setSince_ - kOnsetSlack || whistle->lastOnset <= game.whistleHeard) return;
    game.playingOnWhistle = true;
    game.whistleHeard = whistle->lastOnset;
    game.state = GamePhaseState::Playing;
    ++whistleStarts_;
  }

  // One line in the human log for each change a coach would want to see.
  void reportChanges(const GameState& game) {
    if (!reported_) {
      reported_ = true;
      last_ = game;
      return;
    }
    if (game.state != last_.state)
      spdlog::info("game: {} -> {}{}", stateName(last_.state), stateName(game.state),
                   game.playingOnWhistle ? " (on the whistle)" : "");
    if (game.penalty != last_.penalty)
      spdlog::info("game: penalty {} -> {}", gc::penaltyName(last_.penalty), gc::penaltyName(game.penalty));
    if (game.ourScore != last_.ourScore || game.theirScore != last_.theirScore)
      spdlog::info("game: score {} : {} (ours first)", game.ourScore, game.theirScore);
    if (game.ourKickOff != last_.ourKickOff) spdlog::info("game: kick-off to {}", game.ourKickOff ? "us" : "them");
    if (game.ownGoalSign != last_.ownGoalSign)
      spdlog::info("game: we defend the goal at {}x", game.ownGoalSign < 0.0F ? "-" : "+");
    if (game.firstHalf != last_.firstHalf) spdlog::info("game: {} half", game.firstHalf ? "first" : "second");
    last_ = game;
  }

  static void pressChest(GameState& game) {
    if (game.state != GamePhaseState::Playing) {
      game.state = GamePhaseState::Playing;
      game.penalized = false;
    } else {
      game.penalized = !game.penalized;
    }
    game.penalty = game.penalized ? static_cast<std::uint8_t>(gc::Penalty::Manual) : 0;
  }

  // A whistle may begin a little before the first Set packet arrives (packets come at 2 Hz).
  static constexpr hal::TimeNs kOnsetSlack = 500 * hal::kNsPerMs;

  static constexpr std::uint8_t kStaleWindow = 32;  // 16 s of packets at 2 Hz
  static constexpr int kRestartRun = 4;

  ReceiverSettings settings_;
  gc::Data packet_{};
  bool locked_ = false;
  std::uint32_t lockedSource_ = 0;
  hal::TimeNs lockedAt_ = 0;  // the last packet obeyed
  std::uint8_t lastNumber_ = 0;
  int staleRun_ = 0;
  std::uint64_t otherSource_ = 0;
  std::uint64_t stale_ = 0;
  hal::TimeNs setSince_ = -1;
  GameState last_{};
  bool reported_ = false;
  std::uint64_t accepted_ = 0;
  std::array<std::uint64_t, 5> byError_{};
  std::uint64_t wrongTeam_ = 0;
  std::uint64_t timeouts_ = 0;
  std::uint64_t whistleStarts_ = 0;
  std::uint64_t whistleReverts_ = 0;
  bool chestWasPressed_ = false;
};
}  // namespace

std::unique_ptr<Module> makeGameControllerReceiver(const ModuleEnvironment& environment) {
  return std::make_unique<GameControllerReceiver>(environment);
}
}  // namespace trot::firmware
