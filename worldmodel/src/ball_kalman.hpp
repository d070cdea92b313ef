#pragma once
// Constant-velocity Kalman filter on (x, y, vx, vy), the comparison of section 3.3.
#include <Eigen/Core>

#include "ball_common.hpp"

namespace trot::worldmodel::detail {

class KalmanBallTracker final : public BallTracker {
 public:
  explicit KalmanBallTracker(const BallTrackerParams& params) : params_(params) { reset(); }
  void reset() override;
  const BallEstimate& update(const Vec2* observation, std::int64_t frame) override;
  void transform(const Pose2& motion) override;
  const BallEstimate& estimate() const override { return estimate_; }
  const Eigen::Matrix4d& covariance() const { return p_; }

 private:
  Eigen::Matrix2d measurementNoise(Vec2 observation) const;
  void publish();
  BallTrackerParams params_;
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d p_ = Eigen::Matrix4d::Identity();
  BallEstimate estimate_;
  std::int64_t lastFrame_ = 0;
  bool started_ = false;
};

}  // namespace trot::worldmodel::detail
