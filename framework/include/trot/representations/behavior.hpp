#pragma once
// What the behaviour (Lua or built-in) tells the rest of the robot besides motion: the fields of
// the team message (the team-communication module encodes them; this header is the only contract
// between the two), the LEDs, and which behaviour is running.
#include <array>
#include <cstdint>

#include "trot/framework/fields.hpp"
#include "trot/framework/representation.hpp"
#include "trot/representations/geometry.hpp"

namespace trot {

// Roles of UChile1 (goalie fixed; attacker, supporter, defender dynamic).
enum class PlayerRole : std::uint8_t { None = 0, Goalie = 1, Attacker = 2, Supporter = 3, Defender = 4 };

struct TeamMessageFields {
  TROT_REPRESENTATION(TeamMessageFields);
  PlayerRole role = PlayerRole::None;
  // NUbots' bvrMessage: the modified ball distance (mm) the team compares to choose the chaser
  // without negotiation; lower chases. Large when the ball is unknown.
  float modifiedBallDistanceMm = 1.0e6F;
  bool chasing = false;
  std::uint8_t strategy = 0;           // index into the team's strategy list (NUbots' six)
  std::uint8_t formationPosition = 0;  // position id in the current formation
  std::uint8_t intention = 0;          // free for scripts, e.g. 1 = kicking, 2 = dribbling
  Vec2 kickTarget;                     // field frame, where the last kick should send the ball
  std::uint32_t version = 0;           // counts changes, so the encoder can tell fresh fields
  TROT_FIELDS(role, modifiedBallDistanceMm, chasing, strategy, formationPosition, intention, kickTarget, version)
};

constexpr std::size_t kLedCount = 8;

struct LedColor {
  float r = 0.0F;  // 0..1
  float g = 0.0F;
  float b = 0.0F;
  TROT_FIELDS(r, g, b)
};

struct LedRequest {
  TROT_REPRESENTATION(LedRequest);
  std::array<LedColor, kLedCount> leds{};
  TROT_FIELDS(leds)
};

struct BehaviorStatus {
  TROT_REPRESENTATION(BehaviorStatus);
  std::array<char, 32> behavior{};  // running behaviour, zero-terminated
  std::array<char, 32> state{};
  bool safeMode = false;  // the last tick failed and the safe behaviour ran
  std::uint64_t errors = 0;
  TROT_FIELDS(behavior, state, safeMode, errors)
};

}  // namespace trot
