#include "trot/motion/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace trot::motion {
namespace {

Eigen::Isometry3d jointTransform(const JointSpec& spec, double angle) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(angle, spec.axis));
  t.translate(spec.offset);
  return t;
}

// The leg frame after rotator and abductor (the thigh), in the body frame.
Eigen::Isometry3d thighInBody(const LegSpec& spec, const LegAngles& a) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(spec.shoulder);
  t.rotate(Eigen::AngleAxisd(a.rotator, spec.joints[0].axis));
  t.translate(spec.joints[0].offset);
  t.rotate(Eigen::AngleAxisd(a.abductor, spec.joints[1].axis));
  return t;
}

double wrap(double angle) {
  constexpr double kPi = std::numbers::pi;
  while (angle > kPi) angle -= 2 * kPi;
  while (angle < -kPi) angle += 2 * kPi;
  return angle;
}

double axisSign(const Eigen::Vector3d& axis, int index) { return axis[index] > 0 ? 1.0 : -1.0; }

bool inside(const JointSpec& spec, double angle) { return angle >= spec.min - 1e-9 && angle <= spec.max + 1e-9; }

}  // namespace

LegAngles legAngles(Leg leg, const JointArray& angles) {
  const std::size_t base = legJointBase(leg);
  return {angles[base], angles[base + 1], angles[base + 2]};
}

void setLegAngles(Leg leg, const LegAngles& a, JointArray& angles) {
  const std::size_t base = legJointBase(leg);
  angles[base] = static_cast<float>(a.rotator);
  angles[base + 1] = static_cast<float>(a.abductor);
  angles[base + 2] = static_cast<float>(a.knee);
}

Eigen::Vector3d kneePosition(const RobotModel& model, Leg leg, const LegAngles& angles) {
  const LegSpec& spec = model.leg(leg);
  return thighInBody(spec, angles) * spec.joints[1].offset;
}

Eigen::Vector3d footPosition(const RobotModel& model, Leg leg, const LegAngles& angles) {
  const LegSpec& spec = model.leg(leg);
  const Eigen::Isometry3d thigh = thighInBody(spec, angles) * Eigen::Translation3d(spec.joints[1].offset);
  return thigh * jointTransform(spec.joints[2], angles.knee) * Eigen::Vector3d::Zero();
}

Eigen::Vector3d footPosition(const RobotModel& model, Leg leg, const JointArray& angles) {
  return footPosition(model, leg, legAngles(leg, angles));
}

std::array<Eigen::Vector3d, hal::kLegCount> footPositions(const RobotModel& model, const JointArray& angles) {
  std::array<Eigen::Vector3d, hal::kLegCount> feet;
  for (Leg leg : kLegs) feet[legIndex(leg)] = footPosition(model, leg, angles);
  return feet;
}

IkResult legIk(const RobotModel& model, Leg leg, const Eigen::Vector3d& footInBody) {
  const LegSpec& spec = model.leg(leg);
  const double l1 = -spec.joints[1].offset.z();
  const double l2 = -spec.joints[2].offset.z();
  const double s0 = axisSign(spec.joints[0].axis, 1);
  const double s1 = axisSign(spec.joints[1].axis, 0);
  const double s2 = axisSign(spec.joints[2].axis, 1);
  const Eigen::Vector3d p = footInBody - spec.shoulder;
  IkResult result;
  // The knee alone sets the shoulder-foot distance (law of cosines).
  const double cosKnee = (p.squaredNorm() - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  if (cosKnee > 1.0) {
    result.status = IkStatus::TooFar;
    return result;
  }
  if (cosKnee < -1.0) {
    result.status = IkStatus::TooClose;
    return result;
  }
  const double knee = std::acos(cosKnee);  // the bent-knee branch
  // Leg vector in the thigh frame for that knee: (vx, 0, vz).
  const double phi2 = s2 * knee;
  const double vx = -l2 * std::sin(phi2);
  const double vz = -l1 - l2 * std::cos(phi2);
  // The abductor (about x) sets the sideways component: p.y = -vz * sin(phi1).
  if (std::abs(vz) < 1e-9 || std::abs(p.y()) > std::abs(vz)) {
    result.status = IkStatus::Sideways;
    return result;
  }
  const double phi1 = std::asin(-p.y() / vz);
  const double wx = vx;
  const double wz = vz * std::cos(phi1);
  // The rotator (about y) turns (wx, wz) onto (p.x, p.z).
  const double phi0 = wrap(std::atan2(p.x(), p.z()) - std::atan2(wx, wz));
  result.angles = {s0 * phi0, s1 * phi1, knee};
  const std::array<double, 3> values = {result.angles.rotator, result.angles.abductor, result.angles.knee};
  for (std::size_t j = 0; j < 3; ++j) {
    if (!inside(spec.joints[j], values[j])) {
      result.status = IkStatus::OutsideLimits;
      result.violated = spec.joints[j].joint;
      return result;
    }
  }
  return result;
}

std::string describe(const RobotModel& model, Leg leg, const Eigen::Vector3d& foot, const IkResult& result) {
  const LegSpec& spec = model.leg(leg);
  const double l1 = -spec.joints[1].offset.z();
  const double l2 = -spec.joints[2].offset.z();
  std::ostringstream out;
  out << spec.name << " foot (" << foot.x() << ", " << foot.y() << ", " << foot.z() << ") mm: ";
  const double distance = (foot - spec.shoulder).norm();
  switch (result.status) {
    case IkStatus::Ok: out << "reachable"; break;
    case IkStatus::TooFar: out << "out of reach: " << distance << " mm from the shoulder, max " << l1 + l2; break;
    case IkStatus::TooClose:
      out << "too close: " << distance << " mm from the shoulder, min " << std::abs(l1 - l2);
      break;
    case IkStatus::Sideways: out << "too far sideways for the abductor"; break;
    case IkStatus::OutsideLimits: {
      const JointSpec& joint = model.joint(result.violated);
      out << "needs " << hal::jointName(result.violated) << " outside [" << joint.min << ", " << joint.max << "] rad";
      break;
    }
  }
  return out.str();
}

Eigen::Isometry3d headInBody(const RobotModel& model, const JointArray& angles) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(model.head.neck);
  for (std::size_t j = 0; j < 3; ++j) t = t * jointTransform(model.head.joints[j], angles[j]);
  return t;
}

Eigen::Isometry3d cameraInBody(const RobotModel& model, const JointArray& angles) {
  return headInBody(model, angles) * Eigen::Translation3d(model.head.camera);
}

Eigen::Vector3d supportPlane(const std::array<Eigen::Vector3d, hal::kLegCount>& feet,
                             std::array<double, hal::kLegCount>* clearance) {
  const Eigen::Vector3d& lf = feet[legIndex(Leg::LF)];
  const Eigen::Vector3d& rf = feet[legIndex(Leg::RF)];
  const Eigen::Vector3d& lh = feet[legIndex(Leg::LH)];
  const Eigen::Vector3d& rh = feet[legIndex(Leg::RH)];
  const std::array<Eigen::Vector3d, 4> mid = {(lf + rf) / 2.0, (lh + rh) / 2.0, (lf + lh) / 2.0, (rf + rh) / 2.0};
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& m : mid) {
    const Eigen::Vector3d row(1.0, m.x(), m.y());
    normal += row * row.transpose();
    rhs += row * m.z();
  }
  Eigen::Vector3d plane = normal.ldlt().solve(rhs);
  std::array<double, hal::kLegCount> over{};
  double lowest = 1e300;
  for (std::size_t l = 0; l < hal::kLegCount; ++l) {
    over[l] = feet[l].z() - (plane[0] + plane[1] * feet[l].x() + plane[2] * feet[l].y());
    lowest = std::min(lowest, over[l]);
  }
  plane[0] += lowest;
  if (clearance != nullptr)
    for (std::size_t l = 0; l < hal::kLegCount; ++l) (*clearance)[l] = over[l] - lowest;
  return plane;
}

BodyPose bodyPoseFromFeet(const RobotModel& model, const JointArray& angles) {
  const Eigen::Vector3d coefficients = supportPlane(footPositions(model, angles));
  const Eigen::Vector3d up = Eigen::Vector3d(-coefficients[1], -coefficients[2], 1.0).normalized();
  BodyPose pose;
  pose.pitch = std::asin(std::clamp(-up.x(), -1.0, 1.0));
  pose.roll = std::atan2(up.y(), up.z());
  // The plane passes through (0, 0, c0) in the body frame; the body centre sits above it.
  pose.height = -coefficients[0] * up.z();
  return pose;
}

bool tiltFromAccelerometer(const std::array<float, 3>& acc, double& pitch, double& roll) {
  // At rest the accelerometer reads +g along the body's up direction.
  const Eigen::Vector3d up(acc[0], acc[1], acc[2]);
  const double g = up.norm();
  if (g < 7.0 || g > 12.5) return false;  // moving or no sensor: not a tilt reading
  const Eigen::Vector3d n = up / g;
  pitch = std::asin(std::clamp(-n.x(), -1.0, 1.0));
  roll = std::atan2(n.y(), n.z());
  return true;
}

Eigen::Isometry3d bodyInGround(const BodyPose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(0, 0, pose.height));
  t.rotate(Eigen::AngleAxisd(pose.pitch, Eigen::Vector3d::UnitY()));
  t.rotate(Eigen::AngleAxisd(pose.roll, Eigen::Vector3d::UnitX()));
  return t;
}

Eigen::Isometry3d cameraInGround(const RobotModel& model, const JointArray& angles, const BodyPose& pose) {
  return bodyInGround(pose) * cameraInBody(model, angles);
}

Ray psdRay(const RobotModel& model, const PsdSpec& sensor, const JointArray& angles) {
  if (sensor.frame == ModelFrame::Head) {
    const Eigen::Isometry3d head = headInBody(model, angles);
    return {head * sensor.position, head.linear() * sensor.direction};
  }
  return {sensor.position, sensor.direction};
}

Eigen::Vector3d centreOfMass(const RobotModel& model, const JointArray& angles) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0.0;
  const Eigen::Isometry3d head = headInBody(model, angles);
  for (const MassPoint& m : model.masses) {
    Eigen::Vector3d p = m.position;
    if (m.frame == ModelFrame::Head) {
      p = head * m.position;
    } else if (m.frame != ModelFrame::Body) {
      const Leg leg = static_cast<Leg>(static_cast<int>(m.frame) - static_cast<int>(ModelFrame::LF));
      p = thighInBody(model.leg(leg), legAngles(leg, angles)) * m.position;
    }
    sum += m.massG * p;
    total += m.massG;
  }
  return total > 0 ? Eigen::Vector3d(sum / total) : Eigen::Vector3d::Zero();
}

namespace {
// Pan and nod that put the point on the optical axis for a given tilt; returns the clamp error.
double solvePanNod(const RobotModel& model, const Eigen::Isometry3d& bodyToGround, const Eigen::Vector3d& target,
                   double tilt, HeadAngles& out) {
  const auto& joints = model.head.joints;
  Eigen::Isometry3d panFrame = bodyToGround * Eigen::Translation3d(model.head.neck);
  panFrame = panFrame * jointTransform(joints[0], tilt);
  const Eigen::Vector3d q = panFrame.inverse() * target;
  const double panSign = axisSign(joints[1].axis, 2);
  const double pan = panSign * std::atan2(q.y(), q.x());
  const Eigen::Vector3d r = (jointTransform(joints[1], pan)).inverse() * q;
  const double d = r.x();
  const double h = r.z();
  const double cx = model.head.camera.x();
  const double cz = model.head.camera.z();
  const double radius = std::hypot(d, h);
  double nodUp = 0.0;  // positive: camera up
  if (radius > std::abs(cz) + 1e-6) {
    const double beta = std::atan2(d, h);
    const double base = std::acos(std::clamp(cz / radius, -1.0, 1.0));
    double best = 1e9;
    for (double candidate : {base - beta, -base - beta}) {
      const double ahead = d * std::cos(candidate) + h * std::sin(candidate);
      if (ahead > cx && std::abs(wrap(candidate)) < best) {
        best = std::abs(wrap(candidate));
        nodUp = wrap(candidate);
      }
    }
  }
  const double nodSign = -axisSign(joints[2].axis, 1);
  const double nod = nodSign * nodUp;
  out.tilt = tilt;
  out.pan = std::clamp(pan, joints[1].min, joints[1].max);
  out.nod = std::clamp(nod, joints[2].min, joints[2].max);
  return std::abs(out.pan - pan) + std::abs(out.nod - nod);
}
}  // namespace

HeadAngles lookAt(const RobotModel& model, const Eigen::Vector3d& target, const BodyPose& pose, double preferredTilt) {
  const Eigen::Isometry3d bodyToGround = bodyInGround(pose);
  const auto& tilt = model.head.joints[0];
  HeadAngles best;
  double bestError = solvePanNod(model, bodyToGround, target, std::clamp(preferredTilt, tilt.min, tilt.max), best);
  // When nod cannot reach (a point close to the feet), lower the neck instead.
  constexpr int kTiltSteps = 12;
  for (int i = 0; i <= kTiltSteps && bestError > 1e-6; ++i) {
    const double candidateTilt = tilt.max + (tilt.min - tilt.max) * i / kTiltSteps;
    HeadAngles candidate;
    const double error = solvePanNod(model, bodyToGround, target, candidateTilt, candidate);
    if (error < bestError - 1e-9) {
      bestError = error;
      best = candidate;
    }
  }
  return best;
}

}  // namespace trot::motion
