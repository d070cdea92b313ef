#pragma once
// Pinhole model of the ERS-7 nose camera (208 x 160, 56.9 x 45.2 degrees; Jolly Pochie 3.2) at
// its pose from the kinematic chain (CameraPose). Camera frame: x along the optical axis, y to
// the left, z up, so image x grows against y and image y against z. Robot frame: x forward,
// y left, z up from the ground under the robot. Pixel (i, j) is the square whose centre is at
// (i + 0.5, j + 0.5). Other image sizes keep the field of view and scale the focal length.
#include <Eigen/Core>

#include "trot/representations/geometry.hpp"
#include "trot/representations/motion.hpp"

namespace trot::vision {

struct CameraIntrinsics {
  int width = 208;
  int height = 160;
  float horizontalFovDeg = 56.9F;
  float verticalFovDeg = 45.2F;
  float fx() const;
  float fy() const;
};

class CameraModel {
 public:
  CameraModel() : CameraModel(CameraIntrinsics{}, CameraPose{}) {}
  CameraModel(const CameraIntrinsics& intrinsics, const CameraPose& pose);
  void setPose(const CameraPose& pose);
  void setImageSize(int width, int height);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  float fx() const { return fx_; }
  const Eigen::Vector3f& position() const { return translation_; }

  // Unit direction of the ray through an image point, in the robot frame.
  Eigen::Vector3f ray(float px, float py) const;
  // Image point of a robot-frame point; false when it is behind the camera.
  bool project(const Eigen::Vector3f& point, float& px, float& py) const;
  // Where the ray through (px, py) meets the plane z = heightMm; false when it never does.
  bool intersectPlane(float px, float py, float heightMm, Vec2& out) const;
  // Image row at column px where the ray is level with the ground (may lie outside the image).
  float horizonRow(float px) const;
  // Image row at column px of rays `elevationRad` above level.
  float elevationRow(float px, float elevationRad) const;
  // Angle between the rays through two image points.
  float angleBetween(float px0, float py0, float px1, float py1) const;

 private:
  CameraIntrinsics intrinsics_;
  float fx_ = 1.0F;
  float fy_ = 1.0F;
  Eigen::Matrix3f rotation_ = Eigen::Matrix3f::Identity();  // camera to robot
  Eigen::Vector3f translation_ = Eigen::Vector3f(0.0F, 0.0F, 250.0F);
};

}  // namespace trot::vision

namespace trot::vision {
// A camera at `heightMm` above the ground, panned left by `panRad` and pitched down by
// `tiltDownRad` (pan about z first, then pitch about the panned y). With the ERS-7 head angles
// the pitch down is tilt + nod, as in the simulator.
CameraPose cameraPoseFromAngles(float heightMm, float tiltDownRad, float panRad);
}  // namespace trot::vision
