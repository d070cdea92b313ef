#pragma once
// What the GameController (or, without one, the robot's buttons) says about the game.
#include <array>
#include <cstdint>

#include "trot/framework/fields.hpp"
#include "trot/framework/representation.hpp"
#include "trot/hal/types.hpp"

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

struct RobotIdentity {
  TROT_REPRESENTATION(RobotIdentity);
  std::uint8_t team = 1;
  std::uint8_t player = 1;
  TROT_FIELDS(team, player)
};

}  // namespace trot
