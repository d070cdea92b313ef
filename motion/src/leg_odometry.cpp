#include "trot/motion/leg_odometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

namespace trot::motion {
namespace {

// Each foot's height over the plane through the midpoints of the front, hind, left and right
// pairs of feet (body frame). In a trot each of those pairs holds one stance and one swing foot
// (the diagonals alternate), so all four midpoints are half a lift over the carpet and the plane
// is parallel to it whatever the stride; the stance feet are then the lowest over it and a swing
// foot is higher by its lift. Raw body-frame heights would mix in the body's pitch (the hind
// legs stand longer than the front ones), a plane through the feet themselves the stride.
std::array<double, hal::kLegCount> clearances(const std::array<Eigen::Vector3d, hal::kLegCount>& feet) {
  const auto& lf = feet[legIndex(Leg::LF)];
  const auto& rf = feet[legIndex(Leg::RF)];
  const auto& lh = feet[legIndex(Leg::LH)];
  const auto& rh = feet[legIndex(Leg::RH)];
  const std::array<Eigen::Vector3d, 4> mid = {(lf + rf) / 2.0, (lh + rh) / 2.0, (lf + lh) / 2.0, (rf + rh) / 2.0};
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& m : mid) {
    const Eigen::Vector3d row(1.0, m.x(), m.y());
    a += row * row.transpose();
    b += row * m.z();
  }
  const Eigen::Vector3d plane = a.ldlt().solve(b);
  std::array<double, hal::kLegCount> out{};
  for (std::size_t l = 0; l < hal::kLegCount; ++l)
    out[l] = feet[l].z() - (plane[0] + plane[1] * feet[l].x() + plane[2] * feet[l].y());
  return out;
}

}  // namespace

Pose2 LegOdometry::update(const JointArray& measured) {
  const std::array<Eigen::Vector3d, hal::kLegCount> feet = footPositions(model_, measured);
  const std::array<double, hal::kLegCount> clear = clearances(feet);
  bool finite = true;
  for (const Eigen::Vector3d& f : feet) finite = finite && f.allFinite();
  Pose2 delta;
  if (!finite) {
    valid_ = false;
    return delta;
  }
  const double lowest = *std::min_element(clear.begin(), clear.end());
  const double lowestBefore = *std::min_element(clearance_.begin(), clearance_.end());
  Eigen::Vector2d now = Eigen::Vector2d::Zero(), before = Eigen::Vector2d::Zero();
  int n = 0;
  for (std::size_t l = 0; l < hal::kLegCount; ++l) {
    // On the carpet now and one step ago: a foot that is landing pushes from the next step on.
    stance_[l] = valid_ && clear[l] <= lowest + kStanceToleranceMm && clearance_[l] <= lowestBefore + kStanceToleranceMm;
    if (!stance_[l]) continue;
    now += feet[l].head<2>();
    before += feet_[l].head<2>();
    ++n;
  }
  if (n >= 2) {
    now /= n;
    before /= n;
    // The feet stay put on the carpet, so the body turned against their turn about their
    // centroid and moved against their centroid's motion.
    double cross = 0.0, dot = 0.0;
    for (std::size_t l = 0; l < hal::kLegCount; ++l) {
      if (!stance_[l]) continue;
      const Eigen::Vector2d p = feet_[l].head<2>() - before, q = feet[l].head<2>() - now;
      cross += p.x() * q.y() - p.y() * q.x();
      dot += p.dot(q);
    }
    const double turn = -std::atan2(cross, dot);
    // Foot centroid c (before, in the old frame) stays fixed on the ground; in the new frame it
    // is at `now`. New body = old body moved by t and turned by `turn`: c = t + R(turn) now.
    const double c = std::cos(turn), s = std::sin(turn);
    delta.x = static_cast<float>(before.x() - (c * now.x() - s * now.y()));
    delta.y = static_cast<float>(before.y() - (s * now.x() + c * now.y()));
    delta.theta = static_cast<float>(turn);
  }
  feet_ = feet;
  clearance_ = clear;
  valid_ = true;
  const float c = std::cos(odometry_.theta), s = std::sin(odometry_.theta);
  odometry_.x += c * delta.x - s * delta.y;
  odometry_.y += s * delta.x + c * delta.y;
  odometry_.theta = std::remainder(odometry_.theta + delta.theta, 2.0F * std::numbers::pi_v<float>);
  return delta;
}

}  // namespace trot::motion
