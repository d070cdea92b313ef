#include "ball_kalman.hpp"

#include <Eigen/Dense>

namespace trot::worldmodel::detail {

void KalmanBallTracker::reset() {
  x_.setZero();
  p_.setIdentity();
  estimate_ = {};
  started_ = false;
}

// Distance is measured far worse than direction, so the noise is an ellipse along the line of
// sight rather than a circle.
Eigen::Matrix2d KalmanBallTracker::measurementNoise(Vec2 observation) const {
  const double d = std::hypot(static_cast<double>(observation.x), static_cast<double>(observation.y));
  Eigen::Vector2d u = d > 1e-6 ? Eigen::Vector2d(static_cast<double>(observation.x) / d, static_cast<double>(observation.y) / d) : Eigen::Vector2d(1.0, 0.0);
  const Eigen::Vector2d n(-u.y(), u.x());
  const auto r = static_cast<double>(params_.kalmanRadialSigma);
  const auto t = static_cast<double>(params_.kalmanTangentialSigma);
  return r * r * u * u.transpose() + t * t * n * n.transpose();
}

const BallEstimate& KalmanBallTracker::update(const Vec2* observation, std::int64_t frame) {
  const bool wasStarted = started_;
  const int dt = framesSince(lastFrame_, started_, frame, params_.velocityMaxGap);
  if (observation != nullptr && !finite(*observation)) observation = nullptr;
  if (!estimate_.valid) {
    if (observation == nullptr) return estimate_;
    x_ << static_cast<double>(observation->x), static_cast<double>(observation->y), 0.0, 0.0;
    p_.setZero();
    p_.topLeftCorner<2, 2>() = measurementNoise(*observation);
    const auto sv = static_cast<double>(params_.kalmanInitialSpeedSigma);
    p_(2, 2) = p_(3, 3) = sv * sv;
    publish();
    return estimate_;
  }
  if (wasStarted) {
    const double t = dt;
    Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
    f(0, 2) = f(1, 3) = t;
    const double q = static_cast<double>(params_.kalmanAccelSigma) * static_cast<double>(params_.kalmanAccelSigma);
    Eigen::Matrix4d noise = Eigen::Matrix4d::Zero();
    for (int axis = 0; axis < 2; ++axis) {
      noise(axis, axis) = q * t * t * t * t / 4.0;
      noise(axis, axis + 2) = noise(axis + 2, axis) = q * t * t * t / 2.0;
      noise(axis + 2, axis + 2) = q * t * t;
    }
    x_ = f * x_;
    p_ = f * p_ * f.transpose() + noise;
  }
  if (observation != nullptr) {
    Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
    h(0, 0) = h(1, 1) = 1.0;
    const Eigen::Vector2d innovation = Eigen::Vector2d(static_cast<double>(observation->x), static_cast<double>(observation->y)) - h * x_;
    const Eigen::Matrix2d s = h * p_ * h.transpose() + measurementNoise(*observation);
    const Eigen::Matrix<double, 4, 2> k = p_ * h.transpose() * s.inverse();
    x_ += k * innovation;
    // Joseph form: stays symmetric and positive over long runs.
    const Eigen::Matrix4d a = Eigen::Matrix4d::Identity() - k * h;
    p_ = a * p_ * a.transpose() + k * measurementNoise(*observation) * k.transpose();
  }
  if (!x_.allFinite() || !p_.allFinite()) {
    reset();
    return estimate_;
  }
  publish();
  return estimate_;
}

void KalmanBallTracker::publish() {
  estimate_.position = {static_cast<float>(x_(0)), static_cast<float>(x_(1))};
  estimate_.velocity = {static_cast<float>(x_(2)), static_cast<float>(x_(3))};
  estimate_.valid = true;
}

void KalmanBallTracker::transform(const Pose2& motion) {
  const double c = std::cos(static_cast<double>(motion.theta));
  const double s = std::sin(static_cast<double>(motion.theta));
  Eigen::Matrix2d r;
  r << c, s, -s, c;
  Eigen::Matrix4d big = Eigen::Matrix4d::Zero();
  big.topLeftCorner<2, 2>() = r;
  big.bottomRightCorner<2, 2>() = r;
  x_(0) -= static_cast<double>(motion.x);
  x_(1) -= static_cast<double>(motion.y);
  x_ = big * x_;
  p_ = big * p_ * big.transpose();
  if (estimate_.valid) publish();
}

}  // namespace trot::worldmodel::detail
