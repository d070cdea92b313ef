#pragma once
// The simulator's own small ERS-7 chain: foot positions from leg joints and the camera pose from
// the head joints, with the segment lengths of data/robots/ers7.yaml. It sits behind these two
// functions so that it can be swapped for trot/motion/kinematics.hpp once that lands.
#include <array>

#include "trot/hal/types.hpp"

namespace trot::sim {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<double, 9>;  // row-major

// Feet (LF, RF, LH, RH) in the body frame (mm; x forward, y left, z up).
std::array<Vec3, hal::kLegCount> footPositions(const std::array<float, hal::kJointCount>& angles);

// Camera position (mm) and orientation (camera to body, columns: optical axis, image-left,
// image-up) in the body frame.
void cameraInBody(const std::array<float, hal::kJointCount>& angles, Vec3& position, Mat3& rotation);

Mat3 multiply(const Mat3& a, const Mat3& b);
Vec3 apply(const Mat3& m, const Vec3& v);
Mat3 rotX(double a);
Mat3 rotY(double a);
Mat3 rotZ(double a);

}  // namespace trot::sim
