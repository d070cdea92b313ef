#pragma once
// Kinematics on a RobotModel (Eigen, double precision). Frames:
//   body   origin at the body centre, x forward, y left, z up;
//   ground origin on the ground plane below the body centre, z up, x the body's heading
//          projected on the ground;
//   camera origin at the nose camera, x along the optical axis, y image-left, z image-up.
// Body pitch is positive nose down, roll positive left side up. Nothing here allocates.
#include <array>
#include <string>

#include <Eigen/Geometry>

#include "trot/motion/robot_model.hpp"

namespace trot::motion {

using JointArray = std::array<float, hal::kJointCount>;

struct LegAngles {
  double rotator = 0.0;
  double abductor = 0.0;
  double knee = 0.0;
};

// Foot (and knee) positions in the body frame.
Eigen::Vector3d footPosition(const RobotModel& model, Leg leg, const LegAngles& angles);
Eigen::Vector3d footPosition(const RobotModel& model, Leg leg, const JointArray& angles);
Eigen::Vector3d kneePosition(const RobotModel& model, Leg leg, const LegAngles& angles);
std::array<Eigen::Vector3d, hal::kLegCount> footPositions(const RobotModel& model, const JointArray& angles);
LegAngles legAngles(Leg leg, const JointArray& angles);
void setLegAngles(Leg leg, const LegAngles& legAngles, JointArray& angles);

enum class IkStatus : std::uint8_t { Ok, TooFar, TooClose, Sideways, OutsideLimits };
struct IkResult {
  IkStatus status = IkStatus::Ok;
  LegAngles angles;
  hal::Joint violated = hal::Joint::HeadTilt;  // for OutsideLimits
  bool ok() const { return status == IkStatus::Ok; }
};
// Closed-form leg IK for a foot target in the body frame. Unreachable targets (out of the
// leg's reach, or needing a joint beyond its limits) return a status, never NaN angles.
IkResult legIk(const RobotModel& model, Leg leg, const Eigen::Vector3d& footInBody);
// A readable reason, e.g. "LF foot (250, 62, -20) mm out of reach (max 141 mm)". Allocates:
// for tools and errors, not for the loops.
std::string describe(const RobotModel& model, Leg leg, const Eigen::Vector3d& footInBody, const IkResult& result);

// The nose camera (and the nod frame) in the body frame.
Eigen::Isometry3d headInBody(const RobotModel& model, const JointArray& angles);
Eigen::Isometry3d cameraInBody(const RobotModel& model, const JointArray& angles);

struct BodyPose {
  double pitch = 0.0;   // rad, nose down positive
  double roll = 0.0;    // rad, left side up positive
  double height = 0.0;  // mm, body centre above the ground
};
// The carpet in the body frame, z = c0 + c1 x + c2 y (mm): the least-squares plane through the
// midpoints of the front, hind, left and right pairs of feet, moved down to the lowest foot. In
// a trot each pair holds one stance and one swing foot, so the midpoints are all half a lift up
// and the plane is the carpet under the stance feet whatever the stride; standing, it is the
// plane through the feet. (A plane through the feet themselves would float half a lift up and
// tilt with the stride.) `clearance`, if given, gets each foot's height over it (>= 0).
Eigen::Vector3d supportPlane(const std::array<Eigen::Vector3d, hal::kLegCount>& feet,
                             std::array<double, hal::kLegCount>* clearance = nullptr);
// The body's pose over the ground from supportPlane() of the feet.
BodyPose bodyPoseFromFeet(const RobotModel& model, const JointArray& angles);
// Body pitch and roll from an accelerometer reading (m/s^2, body frame, at rest).
bool tiltFromAccelerometer(const std::array<float, 3>& acceleration, double& pitch, double& roll);
Eigen::Isometry3d bodyInGround(const BodyPose& pose);
// What vision needs: the camera in the ground frame.
Eigen::Isometry3d cameraInGround(const RobotModel& model, const JointArray& angles, const BodyPose& pose);

// Ray of a distance sensor in the body frame (origin, unit direction).
struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;
};
Ray psdRay(const RobotModel& model, const PsdSpec& sensor, const JointArray& angles);
Eigen::Vector3d centreOfMass(const RobotModel& model, const JointArray& angles);

// Head angles (tilt, pan, nod) that point the camera at a point given in the ground frame,
// for a body pose; clamped into the head joints' limits.
struct HeadAngles {
  double tilt = 0.0;
  double pan = 0.0;
  double nod = 0.0;
};
HeadAngles lookAt(const RobotModel& model, const Eigen::Vector3d& pointInGround, const BodyPose& pose,
                  double preferredTilt);

}  // namespace trot::motion
