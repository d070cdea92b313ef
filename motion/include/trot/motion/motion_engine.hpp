#pragma once
// The motion engine without the blackboard: one step() per 5 ms motion cycle turns a
// MotionRequest into joint targets. MotionControl (the module) wraps it; tests drive it directly.
//
// Modes: walk/stand (WalkEngine + HeadControl), keyframe (a motion from the library, blending in
// from the current pose), return (a linear blend from wherever a motion or the safe stance left
// the joints back to the stand pose, at motion.max_joint_speed), safe stance. A keyframe request
// starts a motion on its rising edge (a new name, or the first keyframe request after another
// kind), so a behaviour repeating the request every cycle plays it once. A non-interruptible
// motion runs to its end whatever arrives. Every target is clamped into the joint limits and
// moves at most the servo's speed per step. step() does not allocate.
#include <array>

#include "trot/motion/head_control.hpp"
#include "trot/motion/leg_odometry.hpp"
#include "trot/motion/motion_control.hpp"
#include "trot/motion/motion_file.hpp"
#include "trot/motion/walk_engine.hpp"
#include "trot/representations/motion.hpp"

namespace trot::motion {

struct MotionOutput {
  JointArray angles{};
  JointArray stiffness{};
  MotionKind kind = MotionKind::Stand;
  int motion = -1;  // library index of the playing motion, -1 for none
  int motionStep = 0;
  bool motionFinished = true;
};

struct MotionEngineStats {
  int motionsStarted = 0;
  int unknownMotionRequests = 0;
  int ignoredWhileBusy = 0;
};

class MotionEngine {
 public:
  // Keeps references to model and library: both must outlive the engine.
  MotionEngine(const RobotModel& model, const MotionLibrary& library, const MotionControlParameters& parameters);

  void step(const MotionRequest& request, const JointArray& sensors, MotionOutput& out);

  // What the legs did (LegOdometry on the measured joint angles; nothing in safe stance). The
  // walk's own odometry() is what it asked for.
  const Pose2& odometry() const { return legs_.odometry(); }
  const LegOdometry& legOdometry() const { return legs_; }
  const WalkEngine& walk() const { return walk_; }
  const MotionEngineStats& stats() const { return stats_; }
  const JointArray& standPose() const { return stand_; }

 private:
  enum class Mode : std::uint8_t { Walk, Keyframe, Return, Safe };
  void startReturn();
  void walkStep(const MotionRequest& request, bool stopWalking, JointArray& target);
  bool tryStart(const MotionRequest& request);

  const RobotModel& model_;
  const MotionLibrary& library_;
  MotionControlParameters parameters_;
  WalkEngine walk_;
  LegOdometry legs_;
  HeadControl head_;
  JointArray stand_{};
  JointArray safe_{};
  JointArray current_{};
  JointArray start_{};
  JointArray returnFrom_{};
  Mode mode_ = Mode::Return;
  bool initialised_ = false;
  int motion_ = -1;
  int motionStep_ = 0;
  int returnStep_ = 0;
  int returnSteps_ = 1;
  bool lastWasKeyframe_ = false;
  MotionName lastName_{};
  MotionEngineStats stats_;
};

}  // namespace trot::motion
