#include "receiver.hpp"

#include <nlohmann/json.hpp>

#include "trot/protocol/gamecontroller.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/network.hpp"

namespace trot::firmware {
namespace {
namespace gc = protocol::gc;

class GameControllerReceiver final : public Module {
 public:
  explicit GameControllerReceiver(const ModuleEnvironment& env)
      : port_(static_cast<std::uint16_t>(env.config.getInt("network.gamecontroller_port"))),
        timeout_(static_cast<hal::TimeNs>(env.config.getDouble("gamecontroller.timeout_s") * 1e9)) {}
  std::string_view name() const override { return "GameControllerReceiver"; }
  void declare(Declarations& d) const override {
    d.reads<FrameInfo>().reads<NetworkInbox>().reads<RobotIdentity>().reads<ButtonInput>().writes<GameState>();
  }

  void run(const ModuleContext& context) override {
    const auto& frame = context.read<FrameInfo>();
    const auto& inbox = context.read<NetworkInbox>();
    const auto& identity = context.read<RobotIdentity>();
    auto& game = context.write<GameState>();
    for (const auto& ref : inbox.pool.packets) {
      if (ref.port != port_) continue;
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
      accept(game, ours, identity.player, frame.time);
    }
    if (game.fromGameController && frame.time - game.lastPacket > timeout_) {
      // Silence: from now on the buttons decide, starting from what the GameController last said.
      game.fromGameController = false;
      ++timeouts_;
    }
    const bool chest = context.read<ButtonInput>().pressed[static_cast<std::size_t>(hal::Button::Chest)];
    if (!game.fromGameController && chest && !chestWasPressed_) pressChest(game);
    chestWasPressed_ = chest;
  }

  std::string_view statsKey() const override { return "gamecontroller"; }
  std::string statsJson() const override {
    nlohmann::json j = {{"accepted", accepted_},     {"wrong_size", byError_[1]}, {"wrong_header", byError_[2]},
                        {"wrong_version", byError_[3]}, {"bad_value", byError_[4]}, {"wrong_team", wrongTeam_},
                        {"timeouts", timeouts_}};
    return j.dump();
  }

 private:
  void drop(GameState& game, gc::Error error) {
    ++byError_[static_cast<std::size_t>(error)];
    ++game.packetsDropped;
  }

  void accept(GameState& game, int ours, int player, hal::TimeNs now) {
    const auto& us = packet_.teams[static_cast<std::size_t>(ours)];
    const auto& them = packet_.teams[static_cast<std::size_t>(1 - ours)];
    game.state = static_cast<GamePhaseState>(packet_.state);
    game.firstHalf = packet_.firstHalf != 0;
    game.ourKickOff = packet_.kickingTeam == us.teamNumber;
    game.setPlay = packet_.setPlay;
    game.secsRemaining = packet_.secsRemaining;
    game.secondaryTime = packet_.secondaryTime;
    game.ourScore = us.score;
    game.theirScore = them.score;
    game.ourColour = us.fieldPlayerColour;
    if (player >= 1 && static_cast<std::size_t>(player) <= gc::kMaxPlayers) {
      const auto& info = us.players[static_cast<std::size_t>(player - 1)];
      game.penalty = info.penalty;
      game.secsTillUnpenalised = info.secsTillUnpenalised;
      game.penalized = info.penalty != 0;
    }
    game.fromGameController = true;
    game.lastPacket = now;
    ++game.packetsAccepted;
    ++accepted_;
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

  std::uint16_t port_;
  hal::TimeNs timeout_;
  gc::Data packet_{};
  std::uint64_t accepted_ = 0;
  std::array<std::uint64_t, 5> byError_{};
  std::uint64_t wrongTeam_ = 0;
  std::uint64_t timeouts_ = 0;
  bool chestWasPressed_ = false;
};
}  // namespace

std::unique_ptr<Module> makeGameControllerReceiver(const ModuleEnvironment& environment) {
  return std::make_unique<GameControllerReceiver>(environment);
}
}  // namespace trot::firmware
