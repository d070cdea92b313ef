#include "trot/vision/camera_model.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace trot::vision {
namespace {
float degToRad(float deg) { return deg * std::numbers::pi_v<float> / 180.0F; }
}  // namespace

float CameraIntrinsics::fx() const {
  return static_cast<float>(width) / 2.0F / std::tan(degToRad(horizontalFovDeg) / 2.0F);
}
float CameraIntrinsics::fy() const {
  return static_cast<float>(height) / 2.0F / std::tan(degToRad(verticalFovDeg) / 2.0F);
}

CameraModel::CameraModel(const CameraIntrinsics& intrinsics, const CameraPose& pose) : intrinsics_(intrinsics) {
  fx_ = intrinsics_.fx();
  fy_ = intrinsics_.fy();
  setPose(pose);
}

void CameraModel::setPose(const CameraPose& pose) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rotation_(r, c) = pose.rotation[static_cast<std::size_t>(r * 3 + c)];
  translation_ = Eigen::Vector3f(pose.translation[0], pose.translation[1], pose.translation[2]);
}

void CameraModel::setImageSize(int width, int height) {
  if (width == intrinsics_.width && height == intrinsics_.height) return;
  intrinsics_.width = width;
  intrinsics_.height = height;
  fx_ = intrinsics_.fx();
  fy_ = intrinsics_.fy();
}

Eigen::Vector3f CameraModel::ray(float px, float py) const {
  const Eigen::Vector3f camera(1.0F, -(px + 0.5F - static_cast<float>(intrinsics_.width) / 2.0F) / fx_,
                               -(py + 0.5F - static_cast<float>(intrinsics_.height) / 2.0F) / fy_);
  return (rotation_ * camera).normalized();
}

bool CameraModel::project(const Eigen::Vector3f& point, float& px, float& py) const {
  const Eigen::Vector3f camera = rotation_.transpose() * (point - translation_);
  if (camera.x() <= 1e-3F) return false;
  px = -camera.y() / camera.x() * fx_ + static_cast<float>(intrinsics_.width) / 2.0F - 0.5F;
  py = -camera.z() / camera.x() * fy_ + static_cast<float>(intrinsics_.height) / 2.0F - 0.5F;
  return true;
}

bool CameraModel::intersectPlane(float px, float py, float heightMm, Vec2& out) const {
  const Eigen::Vector3f d = ray(px, py);
  const float dz = heightMm - translation_.z();
  if (std::abs(d.z()) < 1e-6F) return false;
  const float t = dz / d.z();
  if (t <= 0.0F) return false;
  out.x = translation_.x() + t * d.x();
  out.y = translation_.y() + t * d.y();
  return true;
}

float CameraModel::elevationRow(float px, float elevationRad) const {
  // A camera-frame direction (1, a, b) has robot-frame z = R20 + R21 a + R22 b, linear in b, so
  // the level row is solved exactly. Other elevations are found by bisection on b: along one
  // column the elevation falls as the row grows.
  const float a = -(px + 0.5F - static_cast<float>(intrinsics_.width) / 2.0F) / fx_;
  const auto rowOf = [&](float b) { return -b * fy_ + static_cast<float>(intrinsics_.height) / 2.0F - 0.5F; };
  if (elevationRad == 0.0F) {
    const float r20 = rotation_(2, 0);
    const float r21 = rotation_(2, 1);
    const float r22 = rotation_(2, 2);
    if (std::abs(r22) < 1e-6F) return r20 + r21 * a > 0.0F ? 1e6F : -1e6F;
    return rowOf(-(r20 + r21 * a) / r22);
  }
  // Whether direction b lies below the elevation: z / |(x, y)| < tan(elevation), compared
  // without a square root or an arc tangent (the bisection asks 40 times a call).
  const float t = std::tan(std::clamp(elevationRad, -1.5707F, 1.5707F));
  const auto below = [&](float b) {
    const Eigen::Vector3f d = rotation_ * Eigen::Vector3f(1.0F, a, b);
    const float z = d.z(), level2 = d.x() * d.x() + d.y() * d.y();
    const float bound2 = t * t * level2;
    return t >= 0.0F ? (z < 0.0F || z * z < bound2) : (z < 0.0F && z * z > bound2);
  };
  const auto above = [&](float b) {
    const Eigen::Vector3f d = rotation_ * Eigen::Vector3f(1.0F, a, b);
    const float z = d.z(), level2 = d.x() * d.x() + d.y() * d.y();
    const float bound2 = t * t * level2;
    return t >= 0.0F ? (z > 0.0F && z * z > bound2) : (z >= 0.0F || z * z < bound2);
  };
  float lo = -10.0F;  // about 84 degrees below the optical axis
  float hi = 10.0F;
  if (above(lo)) return rowOf(lo);
  if (below(hi)) return rowOf(hi);
  for (int i = 0; i < 40; ++i) {
    const float mid = (lo + hi) / 2.0F;
    (below(mid) ? lo : hi) = mid;
  }
  return rowOf((lo + hi) / 2.0F);
}

float CameraModel::horizonRow(float px) const { return elevationRow(px, 0.0F); }

float CameraModel::angleBetween(float px0, float py0, float px1, float py1) const {
  const float c = ray(px0, py0).dot(ray(px1, py1));
  return std::acos(std::clamp(c, -1.0F, 1.0F));
}

}  // namespace trot::vision

namespace trot::vision {
CameraPose cameraPoseFromAngles(float heightMm, float tiltDownRad, float panRad) {
  const Eigen::Matrix3f r =
      (Eigen::AngleAxisf(panRad, Eigen::Vector3f::UnitZ()) * Eigen::AngleAxisf(tiltDownRad, Eigen::Vector3f::UnitY()))
          .toRotationMatrix();
  CameraPose pose;
  pose.translation = {0.0F, 0.0F, heightMm};
  for (int row = 0; row < 3; ++row)
    for (int c = 0; c < 3; ++c) pose.rotation[static_cast<std::size_t>(row * 3 + c)] = r(row, c);
  pose.valid = true;
  return pose;
}
}  // namespace trot::vision
