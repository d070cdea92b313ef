#pragma once
// The robot model (data/robots/*.yaml): segment lengths, joint axes and limits, mass points,
// camera intrinsics and distance-sensor placement. Motion, vision and the simulator all read it
// through this loader, so the robot is described once.
//
//   trot::motion::RobotModel model = trot::motion::loadRobotModel(trot::motion::defaultRobotModelPath());
//
// Every error throws RobotModelError whose message names file:line, the field and the allowed
// range. Kinematics on the model: trot/motion/kinematics.hpp.
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "trot/hal/types.hpp"

namespace trot::motion {

class RobotModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Leg : std::uint8_t { LF, RF, LH, RH };
constexpr std::array<Leg, hal::kLegCount> kLegs = {Leg::LF, Leg::RF, Leg::LH, Leg::RH};
constexpr std::size_t legIndex(Leg leg) { return static_cast<std::size_t>(leg); }
// The HAL index of a leg's first joint (rotator); abductor and knee follow.
constexpr std::size_t legJointBase(Leg leg) { return 3 + hal::kJointsPerLeg * legIndex(leg); }
constexpr bool isFront(Leg leg) { return leg == Leg::LF || leg == Leg::RF; }
constexpr bool isLeft(Leg leg) { return leg == Leg::LF || leg == Leg::LH; }

struct JointSpec {
  hal::Joint joint = hal::Joint::HeadTilt;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();  // unit, in the frame the joint sits in
  double min = 0.0;                                 // rad
  double max = 0.0;                                 // rad
  double speed = 0.0;                               // rad/s, the servo's limit
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // mm, from this joint to the next element
};

struct LegSpec {
  std::string name;
  Eigen::Vector3d shoulder = Eigen::Vector3d::Zero();  // mm, body frame
  std::array<JointSpec, hal::kJointsPerLeg> joints;   // rotator, abductor, knee
};

struct HeadSpec {
  Eigen::Vector3d neck = Eigen::Vector3d::Zero();  // mm, body frame: the tilt joint
  std::array<JointSpec, 3> joints;                 // tilt, pan, nod
  Eigen::Vector3d camera = Eigen::Vector3d::Zero();  // mm, camera origin in the nod frame
};

struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fovX = 0.0;  // rad
  double fovY = 0.0;  // rad
  double focalX() const;  // pixels
  double focalY() const;
};

enum class ModelFrame : std::uint8_t { Body, Head, LF, RF, LH, RH };

struct PsdSpec {
  std::string name;
  ModelFrame frame = ModelFrame::Body;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit
  double minMm = 0.0;
  double maxMm = 0.0;
};

struct MassPoint {
  std::string name;
  ModelFrame frame = ModelFrame::Body;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double massG = 0.0;
};

struct BodySpec {
  double length = 0.0;
  double width = 0.0;
  double height = 0.0;
  double massG = 0.0;
};

struct RobotModel {
  std::string name;
  std::string source;  // the file it came from
  BodySpec body;
  std::array<LegSpec, hal::kLegCount> legs;  // LF, RF, LH, RH
  HeadSpec head;
  CameraIntrinsics camera;
  std::vector<PsdSpec> psd;
  std::vector<MassPoint> masses;

  const LegSpec& leg(Leg which) const { return legs[legIndex(which)]; }
  const JointSpec& joint(hal::Joint which) const;
  // Clamps every angle into its joint's [min, max].
  void clampToLimits(std::array<float, hal::kJointCount>& angles) const;
  bool withinLimits(const std::array<float, hal::kJointCount>& angles, double tolerance = 1e-6) const;
};

// data/robots/ers7.yaml of the source tree (or of the install, when deployed).
std::string defaultRobotModelPath();
std::string defaultDataDir();
RobotModel loadRobotModel(const std::string& path);
RobotModel parseRobotModel(const std::string& text, const std::string& sourceName);

}  // namespace trot::motion
