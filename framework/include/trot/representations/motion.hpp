#pragma once
// What behaviours ask of motion, and what motion reports back. These cross between the loops.
#include <array>
#include <cstdint>

#include "trot/framework/fields.hpp"
#include "trot/framework/representation.hpp"
#include "trot/hal/types.hpp"
#include "trot/representations/geometry.hpp"

namespace trot {

constexpr std::size_t kMotionNameLength = 32;
using MotionName = std::array<char, kMotionNameLength>;

enum class MotionKind : std::uint8_t { Stand, Walk, Keyframe, SafeStance };
enum class HeadMode : std::uint8_t { Angles, LookAtRobotPoint, Scan };

struct HeadRequest {
  HeadMode mode = HeadMode::Angles;
  float tilt = 0.0F;  // rad, for Angles
  float pan = 0.0F;
  float nod = 0.0F;
  Vec2 target;                  // mm, robot frame, for LookAtRobotPoint
  std::uint8_t scanPattern = 0;  // pattern id, for Scan
  TROT_FIELDS(mode, tilt, pan, nod, target, scanPattern)
};

struct MotionRequest {
  TROT_REPRESENTATION(MotionRequest);
  MotionKind kind = MotionKind::Stand;
  Pose2 walk;         // mm/s forward, mm/s left, rad/s turn
  MotionName motion{};  // keyframe motion name, zero-terminated
  HeadRequest head;
  std::uint64_t sequence = 0;  // new each cognition cycle; the motion watchdog looks at it
  hal::TimeNs timestamp = 0;
  TROT_FIELDS(kind, walk, motion, head, sequence, timestamp)
};

struct MotionInfo {
  TROT_REPRESENTATION(MotionInfo);
  MotionKind kind = MotionKind::Stand;
  MotionName motion{};
  bool motionFinished = true;
  Pose2 odometry;  // accumulated since start, mm and rad in the robot's starting frame
  bool watchdogActive = false;
  std::uint64_t watchdogTrips = 0;
  TROT_FIELDS(kind, motion, motionFinished, odometry, watchdogActive, watchdogTrips)
};

// The camera's pose relative to the ground under the robot, from the kinematic chain.
struct CameraPose {
  TROT_REPRESENTATION(CameraPose);
  std::array<float, 3> translation{0.0F, 0.0F, 250.0F};  // mm, robot frame
  std::array<float, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major, camera to robot frame
  bool valid = false;
  TROT_FIELDS(translation, rotation, valid)
};

// Motion loop only.
struct JointSensorData {
  TROT_REPRESENTATION(JointSensorData);
  std::array<float, hal::kJointCount> angles{};
  hal::TimeNs timestamp = 0;
  TROT_FIELDS(angles, timestamp)
};

struct MotionInput {
  TROT_REPRESENTATION(MotionInput);
  MotionRequest request;
  bool fresh = false;  // a new request arrived this step
  hal::TimeNs requestAge = 0;
  TROT_FIELDS(request, fresh, requestAge)
};

struct JointRequest {
  TROT_REPRESENTATION(JointRequest);
  std::array<float, hal::kJointCount> angles{};
  std::array<float, hal::kJointCount> stiffness{};
  MotionName motion{};             // keyframe motion playing (empty when none), for JointTargets
  std::uint16_t motionStep = 0;    // its step, 0-based
  TROT_FIELDS(angles, stiffness, motion, motionStep)
};

}  // namespace trot
