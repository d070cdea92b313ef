#pragma once
// The world model: where the robot is, where the ball is, what the team knows.
#include <array>
#include <cstdint>

#include "trot/framework/fields.hpp"
#include "trot/framework/fixed_vector.hpp"
#include "trot/framework/representation.hpp"
#include "trot/hal/types.hpp"
#include "trot/representations/geometry.hpp"

namespace trot {

struct RobotPose {
  TROT_REPRESENTATION(RobotPose);
  Pose2 pose;                         // field frame
  std::array<float, 9> covariance{};  // x, y, theta; row-major
  float confidence = 0.0F;            // 0..1
  TROT_FIELDS(pose, covariance, confidence)
};

struct BallModel {
  TROT_REPRESENTATION(BallModel);
  bool seenThisFrame = false;
  Vec2 position;          // robot frame, mm
  Vec2 velocity;          // robot frame, mm per frame
  Vec2 fieldPosition;     // field frame, mm
  hal::TimeNs lastSeen = 0;
  hal::TimeNs age = 0;    // since last seen
  float confidence = 0.0F;
  TROT_FIELDS(seenThisFrame, position, velocity, fieldPosition, lastSeen, age, confidence)
};

struct Teammate {
  std::uint8_t player = 0;
  Pose2 pose;
  float poseConfidence = 0.0F;
  Vec2 ball;               // field frame
  float ballConfidence = 0.0F;
  hal::TimeNs ballAge = 0;
  hal::TimeNs received = 0;
  std::uint8_t role = 0;
  float ballDistanceMm = 0.0F;
  bool fallen = false;
  // How long ago at `now` the mate last saw its ball: its age when sent plus the time since.
  hal::TimeNs ballAgeAt(hal::TimeNs now) const {
    return (ballAge > 0 ? ballAge : 0) + (now > received ? now - received : 0);
  }
  TROT_FIELDS(player, pose, poseConfidence, ball, ballConfidence, ballAge, received, role, ballDistanceMm, fallen)
};

struct TeammateStates {
  TROT_REPRESENTATION(TeammateStates);
  FixedVector<Teammate, 6> mates;
  TROT_FIELDS(mates)
};

struct TeamBall {
  TROT_REPRESENTATION(TeamBall);
  bool valid = false;
  Vec2 position;  // field frame
  Vec2 velocity;
  hal::TimeNs age = 0;
  std::uint8_t contributors = 0;
  float confidence = 0.0F;
  TROT_FIELDS(valid, position, velocity, age, contributors, confidence)
};

}  // namespace trot
