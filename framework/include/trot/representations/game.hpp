#pragma once
// What the GameController (or, without one, the robot's buttons) says about the game.
#include <array>
#include <cstdint>
#include <numbers>

#include "trot/framework/fields.hpp"
#include "trot/framework/representation.hpp"
#include "trot/hal/types.hpp"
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
  std::uint8_t ourColour = 0;  // GameController team colour code (0 blue, 1 red, 2 yellow, 3 black, ...)
  // The goal the team defends: -1 the one at -x (sky-blue), +1 the one at +x (yellow). From our
  // place in the packet's teams[] (see gamecontroller.first_listed_goal), or by the colour rule.
  float ownGoalSign = -1.0F;
  std::uint8_t teamIndex = 255;  // our place in the last packet's teams[]; 255: no packet yet
  bool penalized = false;
  std::uint8_t penalty = 0;
  std::uint8_t secsTillUnpenalised = 0;
  bool substitute = false;      // the GameController lists this player as a substitute: out of play
  // Set, but the referee's whistle was heard: the robot plays (state says Playing) until the
  // GameController confirms with Playing, or goes back to Set when it does not in time.
  bool playingOnWhistle = false;
  hal::TimeNs whistleHeard = -1;
  std::uint16_t messageBudget = 0;  // team messages our team may still send this game
  std::uint8_t playersOnTeam = 0;   // our players the GameController lists as neither substitute nor picked up
  bool fromGameController = false;  // false: buttons only
  hal::TimeNs lastPacket = 0;
  std::uint32_t lastPacketSource = 0;  // IPv4 (host order) of the last valid packet's sender: return data goes there
  std::uint64_t packetsAccepted = 0;
  std::uint64_t packetsDropped = 0;
  TROT_FIELDS(state, firstHalf, ourKickOff, setPlay, secsRemaining, secondaryTime, ourScore, theirScore, ourColour,
              ownGoalSign, teamIndex, penalized, penalty, secsTillUnpenalised, substitute, playingOnWhistle, whistleHeard,
              messageBudget, playersOnTeam, fromGameController, lastPacket, lastPacketSource, packetsAccepted,
              packetsDropped)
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
// The team frame of the side the team defends now.
inline TeamFrame teamFrameOf(const GameState& game) { return {game.ownGoalSign < 0.0F ? 1.0F : -1.0F}; }

struct RobotIdentity {
  TROT_REPRESENTATION(RobotIdentity);
  std::uint8_t team = 1;
  std::uint8_t player = 1;
  TROT_FIELDS(team, player)
};

}  // namespace trot
