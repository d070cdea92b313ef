#pragma once
// What the GameController (or, without one, the robot's buttons) says about the game.
#include <array>
#include <cstdint>
#include <numbers>

#include "trot/framework/fields.hpp"
#include "trot/framework/representation.hpp"
#include "trot/hal/types.hpp"
#include "trot/protocol/gamecontroller.hpp"
#include "trot/representations/geometry.hpp"

namespace trot {

enum class GamePhaseState : std::uint8_t { Initial = 0, Ready = 1, Set = 2, Playing = 3, Finished = 4, Standby = 5 };

struct GameState {
  TROT_REPRESENTATION(GameState);
  GamePhaseState state = GamePhaseState::Initial;
  bool firstHalf = true;
  bool ourKickOff = false;
  std::uint8_t setPlay = 0;
  std::int16_t secsRemaining = 0;
  std::int16_t secondaryTime = 0;
  std::uint8_t ourScore = 0;
  std::uint8_t theirScore = 0;
  std::uint8_t ourColour = 0;  // GameController team colour code
  bool penalized = false;
  std::uint8_t penalty = 0;
  std::uint8_t secsTillUnpenalised = 0;
  bool fromGameController = false;  // false: buttons only
  hal::TimeNs lastPacket = 0;
  std::uint64_t packetsAccepted = 0;
  std::uint64_t packetsDropped = 0;
  TROT_FIELDS(state, firstHalf, ourKickOff, setPlay, secsRemaining, secondaryTime, ourScore, theirScore, ourColour,
              penalized, penalty, secsTillUnpenalised, fromGameController, lastPacket, packetsAccepted, packetsDropped)
};

// The team frame: the field frame turned so that x points at the goal the team attacks and its own
// goal lies at -x, the frame strategies are written in. For a team defending +x it is the field
// frame turned by pi; that turn is its own inverse, so the same calls map field -> team and back.
struct TeamFrame {
  float sign = 1.0F;  // +1: the field frame itself; -1: turned by pi
  Vec2 point(Vec2 p) const { return {sign * p.x, sign * p.y}; }
  Vec2 vector(Vec2 v) const { return point(v); }
  Pose2 pose(Pose2 p) const {
    if (sign > 0.0F) return p;
    const float turned = p.theta > 0.0F ? p.theta - std::numbers::pi_v<float> : p.theta + std::numbers::pi_v<float>;
    return {-p.x, -p.y, turned};
  }
};
// From the colour the GameController gives the team (protocol::gc::ownGoalSign has the rule).
inline TeamFrame teamFrameOf(const GameState& game) {
  return {protocol::gc::ownGoalSign(game.ourColour) < 0.0 ? 1.0F : -1.0F};
}

struct RobotIdentity {
  TROT_REPRESENTATION(RobotIdentity);
  std::uint8_t team = 1;
  std::uint8_t player = 1;
  TROT_FIELDS(team, player)
};

}  // namespace trot
