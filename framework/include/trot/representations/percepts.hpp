#pragma once
// What vision found in this frame, in robot coordinates (mm, rad; bearing 0 is straight ahead,
// positive to the left).
#include <cstdint>

#include "trot/framework/fields.hpp"
#include "trot/framework/fixed_vector.hpp"
#include "trot/framework/representation.hpp"
#include "trot/representations/geometry.hpp"

namespace trot {

struct BallPercept {
  TROT_REPRESENTATION(BallPercept);
  bool seen = false;
  float bearing = 0.0F;
  float distanceMm = 0.0F;
  Vec2 position;           // robot frame
  Vec2 centerPx;
  float diameterPx = 0.0F;
  float confidence = 0.0F;
  float distanceSigmaMm = 0.0F;
  TROT_FIELDS(seen, bearing, distanceMm, position, centerPx, diameterPx, confidence, distanceSigmaMm)
};

// Landmark ids match the field file's landmark list order.
enum class LandmarkType : std::uint8_t { Beacon, GoalCenter, GoalPostLeft, GoalPostRight };

struct Landmark {
  LandmarkType type = LandmarkType::Beacon;
  std::uint8_t id = 0;          // which beacon or goal (field file index)
  float bearing = 0.0F;
  float distanceMm = 0.0F;      // 0 when unknown (bearing only)
  float bearingSigma = 0.0F;
  float distanceSigmaMm = 0.0F;
  float confidence = 0.0F;
  TROT_FIELDS(type, id, bearing, distanceMm, bearingSigma, distanceSigmaMm, confidence)
};

struct LandmarkPercepts {
  TROT_REPRESENTATION(LandmarkPercepts);
  FixedVector<Landmark, 12> landmarks;
  TROT_FIELDS(landmarks)
};

struct PlayerPercept {
  bool redTeam = false;
  float bearing = 0.0F;
  float distanceMm = 0.0F;
  float confidence = 0.0F;
  TROT_FIELDS(redTeam, bearing, distanceMm, confidence)
};

struct PlayerPercepts {
  TROT_REPRESENTATION(PlayerPercepts);
  FixedVector<PlayerPercept, 8> players;
  TROT_FIELDS(players)
};

struct LinePointPercepts {
  TROT_REPRESENTATION(LinePointPercepts);
  FixedVector<Vec2, 48> points;  // robot frame, on the ground
  TROT_FIELDS(points)
};

}  // namespace trot
