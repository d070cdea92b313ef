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

// What a coach watching the robot wants to know of its behaviour engine: the whole path through
// the combos, the hot-reload counts and the last error with its place and traceback. Fixed
// arrays, so that the loop can hand it on without touching the heap; texts are cut to fit.
struct BehaviorReport {
  TROT_REPRESENTATION(BehaviorReport);
  std::array<char, 96> path{};  // e.g. "attacker/shoot_combo/approach", zero-terminated
  std::array<char, 32> state{};
  std::uint64_t reloads = 0;         // edits swapped in
  std::uint64_t reloadFailures = 0;  // edits (or the first load) rejected
  std::uint64_t tickErrors = 0;      // ticks that failed
  std::uint64_t errorCount = 0;      // every error reported: changes whenever the last error does
  std::array<char, 128> errorFile{};
  std::int32_t errorLine = 0;
  std::array<char, 1024> errorText{};  // message and traceback
  float tickUs = 0.0F;                 // the last tick's wall time
  TROT_FIELDS(path, state, reloads, reloadFailures, tickErrors, errorCount, errorFile, errorLine, errorText, tickUs)
};

}  // namespace trot
