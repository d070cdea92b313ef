#include "body_kinematics.hpp"

#include <cmath>

namespace trot::sim {
namespace {
// data/robots/ers7.yaml: shoulders at (+-65, +-62.5, 0); thigh 69.5; shin 71.5 front, 76.5 hind.
constexpr double kShoulderX = 65.0;
constexpr double kShoulderY = 62.5;
constexpr double kThigh = 69.5;
constexpr double kShinFront = 71.5;
constexpr double kShinHind = 76.5;
constexpr Vec3 kNeck{67.5, 0.0, 19.5};
constexpr double kNeckLength = 80.0;
constexpr Vec3 kCameraInNod{81.0, 0.0, -14.6};
}  // namespace

Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        r[static_cast<std::size_t>(3 * i + j)] += a[static_cast<std::size_t>(3 * i + k)] * b[static_cast<std::size_t>(3 * k + j)];
  return r;
}
Vec3 apply(const Mat3& m, const Vec3& v) {
  return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
          m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
}
Mat3 rotX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {1, 0, 0, 0, c, -s, 0, s, c};
}
Mat3 rotY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c, 0, s, 0, 1, 0, -s, 0, c};
}
Mat3 rotZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c, -s, 0, s, c, 0, 0, 0, 1};
}

std::array<Vec3, hal::kLegCount> footPositions(const std::array<float, hal::kJointCount>& angles) {
  std::array<Vec3, hal::kLegCount> feet{};
  for (std::size_t leg = 0; leg < hal::kLegCount; ++leg) {
    const bool front = leg < 2;
    const bool left = leg % 2 == 0;
    const std::size_t base = 3 + 3 * leg;
    // Axes as in ers7.yaml: rotator about -y, abductor about +x (left) / -x (right), knee about
    // -y (front) / +y (hind).
    const Mat3 rotator = rotY(-static_cast<double>(angles[base]));
    const Mat3 abductor = rotX(left ? angles[base + 1] : -angles[base + 1]);
    const Mat3 knee = rotY(front ? -static_cast<double>(angles[base + 2]) : static_cast<double>(angles[base + 2]));
    const Vec3 shin = sim::apply(knee, {0.0, 0.0, -(front ? kShinFront : kShinHind)});
    const Vec3 lower{shin[0], shin[1], shin[2] - kThigh};
    const Vec3 foot = sim::apply(multiply(rotator, abductor), lower);
    feet[leg] = {foot[0] + (front ? kShoulderX : -kShoulderX), foot[1] + (left ? kShoulderY : -kShoulderY), foot[2]};
  }
  return feet;
}

void cameraInBody(const std::array<float, hal::kJointCount>& angles, Vec3& position, Mat3& rotation) {
  const Mat3 tilt = rotY(-static_cast<double>(angles[static_cast<std::size_t>(hal::Joint::HeadTilt)]));
  const Mat3 pan = rotZ(angles[static_cast<std::size_t>(hal::Joint::HeadPan)]);
  const Mat3 nod = rotY(-static_cast<double>(angles[static_cast<std::size_t>(hal::Joint::HeadNod)]));
  const Mat3 top = multiply(tilt, pan);
  rotation = multiply(top, nod);
  const Vec3 inNod = sim::apply(rotation, kCameraInNod);
  const Vec3 neckTop = sim::apply(tilt, {0.0, 0.0, kNeckLength});
  position = {kNeck[0] + neckTop[0] + inNod[0], kNeck[1] + neckTop[1] + inNod[1], kNeck[2] + neckTop[2] + inNod[2]};
}

}  // namespace trot::sim
