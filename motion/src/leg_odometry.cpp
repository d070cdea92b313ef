#include "trot/motion/leg_odometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace trot::motion {

Pose2 LegOdometry::update(const JointArray& measured) {
  const std::array<Eigen::Vector3d, hal::kLegCount> feet = footPositions(model_, measured);
  std::array<double, hal::kLegCount> clear{};
  supportPlane(feet, &clear);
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
