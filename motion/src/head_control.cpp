#include "trot/motion/head_control.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace trot::motion {

HeadAngles scanAngles(ScanPattern pattern, const HeadParameters& p, double t) {
  const double theta = 2.0 * std::numbers::pi * t / p.scanPeriodS;
  HeadAngles h;
  h.pan = p.scanPanAmplitude * std::cos(theta);
  const double s = std::sin(theta);
  if (pattern == ScanPattern::Ellipse || s >= 0.0) {
    h.tilt = p.scanTiltCentre + p.scanTiltAmplitude * s;
  } else {
    // Lower half: a vertical ellipse from the horizon down to the ground near the feet; both
    // halves meet at sin = 0, so the path is continuous.
    h.tilt = p.scanTiltCentre + (p.scanTiltCentre - p.groundTilt) * s;
  }
  h.nod = 0.0;
  return h;
}

HeadControl::HeadControl(const RobotModel& model, const HeadParameters& parameters)
    : model_(model), parameters_(parameters) {}

void HeadControl::step(const HeadRequest& request, const BodyPose& body, float dt, const HeadAngles& current,
                       HeadAngles& out) {
  HeadAngles target;
  switch (request.mode) {
    case HeadMode::Angles:
      target = {request.tilt, request.pan, request.nod};
      scanTime_ = 0.0;
      break;
    case HeadMode::LookAtRobotPoint:
      target = lookAt(model_, Eigen::Vector3d(request.target.x, request.target.y, parameters_.lookAtHeightMm), body,
                      0.0);
      scanTime_ = 0.0;
      break;
    case HeadMode::Scan: {
      const auto pattern = request.scanPattern == 1 ? ScanPattern::ModifiedEllipse : ScanPattern::Ellipse;
      target = scanAngles(pattern, parameters_, scanTime_);
      scanTime_ += dt;
      break;
    }
  }
  const auto& joints = model_.head.joints;
  const double maxStep = parameters_.maxSpeedRadPerS * dt;
  auto move = [&](double from, double to, const JointSpec& spec) {
    if (!std::isfinite(to)) to = from;
    to = std::clamp(to, spec.min, spec.max);
    const double limit = std::min(maxStep, spec.speed * dt);
    return std::clamp(from + std::clamp(to - from, -limit, limit), spec.min, spec.max);
  };
  out.tilt = move(current.tilt, target.tilt, joints[0]);
  out.pan = move(current.pan, target.pan, joints[1]);
  out.nod = move(current.nod, target.nod, joints[2]);
}

}  // namespace trot::motion
