#pragma once
// The team message: compact, versioned, little-endian, at most 128 bytes (UDP port 10000 + team).
// Fixed-point fields as in FC Portugal's protocol: positions in mm as int16, angles in 1e-4 rad,
// confidences in 1/255. A CRC-32 over the rest ends the packet, so a corrupt or foreign packet is
// dropped and counted, never trusted.
#include <cstddef>
#include <cstdint>

#include "trot/representations/geometry.hpp"

namespace trot::worldmodel {

constexpr std::uint8_t kTeamMessageVersion = 1;
constexpr std::size_t kTeamMessageSize = 44;
static_assert(kTeamMessageSize <= 128);

struct TeamMessage {
  std::uint8_t team = 0;
  std::uint8_t player = 0;
  std::uint16_t sequence = 0;
  Pose2 pose;                       // field frame
  float poseConfidence = 0.0F;      // 0..1
  bool ballValid = false;
  Vec2 ball;                        // field frame, mm
  Vec2 ballVelocity;                // field frame, mm/s
  std::uint32_t ballAgeMs = 0;      // saturates at 65535
  float ballConfidence = 0.0F;
  // From the behaviour (TeamMessageFields).
  std::uint8_t role = 0;
  float modifiedBallDistanceMm = 0.0F;  // saturates at 65535
  bool chasing = false;
  std::uint8_t strategy = 0;
  std::uint8_t formationPosition = 0;
  std::uint8_t intention = 0;
  Vec2 kickTarget;
};

enum class TeamMessageStatus : std::uint8_t { Ok, WrongSize, BadHeader, BadVersion, BadChecksum, BadValue };
const char* teamMessageStatusName(TeamMessageStatus status);

// Writes kTeamMessageSize bytes; returns 0 if the buffer is smaller. Values out of the wire
// range are clamped, non-finite ones sent as 0 with zero confidence.
std::size_t encodeTeamMessage(const TeamMessage& message, std::uint8_t* buffer, std::size_t capacity);
TeamMessageStatus decodeTeamMessage(const std::uint8_t* data, std::size_t size, TeamMessage& out);

}  // namespace trot::worldmodel
