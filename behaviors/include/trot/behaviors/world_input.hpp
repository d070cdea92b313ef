#pragma once
// The representations a behaviour tick sees. A pointer is null when no module provides that
// representation (e.g. before the world model exists); the script then sees the defaults.
#include "trot/representations/behavior.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/motion.hpp"
#include "trot/representations/percepts.hpp"
#include "trot/representations/world.hpp"

namespace trot::behaviors {

struct WorldInput {
  const FrameInfo* frame = nullptr;
  const RobotPose* pose = nullptr;
  const BallModel* ball = nullptr;
  const TeamBall* teamBall = nullptr;
  const TeammateStates* mates = nullptr;
  const PlayerPercepts* players = nullptr;
  const GameState* game = nullptr;
  const MotionInfo* motion = nullptr;
  const RobotIdentity* identity = nullptr;
  PlayerRole role = PlayerRole::None;  // what the script set last tick
  const DistanceData* distance = nullptr;
};

// The frame the script sees the field in (x towards the goal its team attacks); without a game
// state, the field frame.
inline TeamFrame teamFrameOf(const WorldInput& world) {
  return world.game != nullptr ? trot::teamFrameOf(*world.game) : TeamFrame{};
}

}  // namespace trot::behaviors
