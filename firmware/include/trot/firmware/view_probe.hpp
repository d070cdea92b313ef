#pragma once
// What a live view of the robot shows, handed out of the cognition loop once per frame. The loop
// copies a few representations into a lock-free triple buffer and never waits for the reader;
// the camera image is copied only while a reader asks for it. Nothing allocates after
// construction. One reader thread at a time (the view serialises its readers).
#include <atomic>
#include <cstdint>
#include <memory>

#include "trot/framework/blackboard.hpp"
#include "trot/framework/latest_value.hpp"
#include "trot/hal/types.hpp"
#include "trot/representations/behavior.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/motion.hpp"
#include "trot/representations/percepts.hpp"
#include "trot/representations/world.hpp"

namespace trot::firmware {

struct RobotSnapshot {
  bool valid = false;  // false until the first cognition cycle
  std::uint64_t cycle = 0;
  hal::TimeNs time = 0;
  double cycleUs = 0.0;  // the cognition cycle's cost
  RobotIdentity identity;
  RobotPose pose;
  BallModel ball;
  TeamBall teamBall;
  GameState game;
  TeammateStates mates;       // what the team messages it heard say
  TeamMessageFields message;  // what its own team messages say
  BehaviorStatus status;
  BehaviorReport behavior;
  MotionRequest motion;
  BallPercept ballPercept;
  LandmarkPercepts landmarks;
  PlayerPercepts players;
  LinePointPercepts linePoints;
  CameraPose camera;
  std::uint64_t messagesSent = 0;  // team messages, since start
  std::uint64_t messagesHeard = 0;
};

// The snapshot's representations from `board` (those it holds); the cycle's cost and the message
// counts are the caller's. The live probe and the replay of a cycle log share it.
void fillSnapshot(const Blackboard& board, RobotSnapshot& s);

struct CameraShot {
  std::uint64_t sequence = 0;
  std::uint16_t width = 0;
  std::uint16_t height = 0;
  std::array<std::uint8_t, hal::kMaxCameraBytes> yuyv{};
};

// The image of `board`'s CameraImage into `shot`; false (shot untouched) when there is none or it
// does not fit.
bool copyCameraShot(const Blackboard& board, CameraShot& shot);
// The team messages in a cycle's inbox and outbox on `teamPort`.
std::uint64_t teamPacketsSent(const Blackboard& board, std::uint16_t teamPort);
std::uint64_t teamPacketsHeard(const Blackboard& board, std::uint16_t teamPort);

class ViewProbe {
 public:
  // `teamPort`: the UDP port of the robot's team messages, to count them.
  explicit ViewProbe(std::uint16_t teamPort);

  // Cognition loop: after the cycle's modules ran.
  void publish(const Blackboard& board, hal::TimeNs cycleCost);

  // Reader: the newest snapshot (valid until the next call).
  const RobotSnapshot& latest();
  // Reader: the newest camera frame, copied while wantCamera(true); sequence 0 before the first.
  const CameraShot& latestCamera();
  void wantCamera(bool on) { cameraWanted_.store(on, std::memory_order_relaxed); }

 private:
  void copyCamera(const Blackboard& board);

  std::uint16_t teamPort_;
  std::uint64_t sent_ = 0;
  std::uint64_t heard_ = 0;
  std::atomic<bool> cameraWanted_{false};
  std::unique_ptr<LatestValue<RobotSnapshot>> snapshots_;
  std::unique_ptr<LatestValue<CameraShot>> camera_;
};

}  // namespace trot::firmware
