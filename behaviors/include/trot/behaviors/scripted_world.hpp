#pragma once
// A scripted world for behaviour tests and `trot behave`: a YAML file sets the representations
// a behaviour reads, changes them from given ticks on, and can move the robot by its own walk
// requests (a kinematic toy, not the simulator), so approach-and-shoot can be tested alone.
//
//   period_ms: 40
//   kinematic: true          # integrate the requested walk into self's pose
//   world:                   # initial values; every key optional
//     player: 2
//     self: {x: 0, y: 0, theta: 0, confidence: 0.9}
//     ball: {seen: true, fieldX: 1000, fieldY: 0, vx: 0, vy: 0, age: 0, confidence: 1}
//     teamBall: {valid: true, x: 1000, y: 0}
//     teammates: [{player: 1, x: -2500, y: 0, ballDistance: 3000}]
//     opponents: [{distance: 800, bearing: 0.3}]
//     game: {state: playing, ourScore: 0, theirScore: 1, secsRemaining: 300, firstHalf: false}
//   at:                      # from tick N on (ticks count from 1)
//     - tick: 20
//       ball: {seen: false, age: 3}
//   expect: [...]            # checks for `trot behave --check` (see behave.hpp)
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "trot/behaviors/requests.hpp"
#include "trot/behaviors/world_input.hpp"

namespace trot::behaviors {

class ScriptedWorld {
 public:
  ScriptedWorld();
  // Throws std::runtime_error naming file:line and the field on bad input.
  void loadFile(const std::string& path);
  void loadText(const std::string& yaml, const std::string& sourceName);

  // Prepares tick n (1-based): applies the changes due, advances time.
  void beginTick(int n);
  // Lets the requests of the tick act on the world (kinematic mode only).
  void endTick(const Requests& requests);
  const WorldInput& input() const { return input_; }
  RobotPose& pose() { return pose_; }
  BallModel& ball() { return ball_; }
  GameState& game() { return game_; }
  const YAML::Node& expectations() const { return expect_; }
  double periodS() const { return periodS_; }

 private:
  void loadNode(const YAML::Node& root, const std::string& sourceName);
  void apply(const YAML::Node& node);
  void deriveBall(bool fieldGiven);

  std::string source_;
  double periodS_ = 0.04;
  bool kinematic_ = false;
  std::vector<std::pair<int, YAML::Node>> changes_;
  YAML::Node expect_;
  FrameInfo frame_;
  RobotPose pose_;
  BallModel ball_;
  TeamBall teamBall_;
  TeammateStates mates_;
  PlayerPercepts players_;
  GameState game_;
  MotionInfo motion_;
  RobotIdentity identity_;
  double keyframeLeftS_ = 0.0;
  WorldInput input_;
};

}  // namespace trot::behaviors
