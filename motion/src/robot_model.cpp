#include "trot/motion/robot_model.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "trot/hal/types.hpp"
#include "trot/util/read_file.hpp"

#ifndef TROT_DEFAULT_DATA_DIR
#define TROT_DEFAULT_DATA_DIR "data"
#endif

namespace trot::motion {
namespace {

// Every check reports where: file:line, the field's dotted path, what is allowed.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field, const std::string& what) const {
    const int line = node.IsDefined() ? node.Mark().line + 1 : 0;
    std::ostringstream out;
    out << source_ << ":" << (line > 0 ? std::to_string(line) : std::string("?")) << ": " << field << ": " << what;
    throw RobotModelError(out.str());
  }

  YAML::Node child(const YAML::Node& parent, const std::string& key, const std::string& field) const {
    if (!parent.IsMap()) fail(parent, field, "expected a map");
    YAML::Node node = parent[key];
    if (!node.IsDefined()) fail(parent, field + "." + key, "missing");
    return node;
  }

  double number(const YAML::Node& parent, const std::string& key, const std::string& field, double min,
                double max) const {
    const YAML::Node node = child(parent, key, field);
    const std::string path = field + "." + key;
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, path, "expected a number");
    }
    if (!std::isfinite(value) || value < min || value > max) {
      std::ostringstream out;
      out << "value " << node.Scalar() << " out of range [" << min << ", " << max << "]";
      fail(node, path, out.str());
    }
    return value;
  }

  std::string text(const YAML::Node& parent, const std::string& key, const std::string& field) const {
    const YAML::Node node = child(parent, key, field);
    if (!node.IsScalar()) fail(node, field + "." + key, "expected a string");
    return node.Scalar();
  }

  Eigen::Vector3d vector(const YAML::Node& parent, const std::string& key, const std::string& field,
                         double limit) const {
    const YAML::Node node = child(parent, key, field);
    const std::string path = field + "." + key;
    if (!node.IsSequence() || node.size() != 3) fail(node, path, "expected [x, y, z]");
    Eigen::Vector3d v;
    for (std::size_t i = 0; i < 3; ++i) {
      double value = 0.0;
      try {
        value = node[i].as<double>();
      } catch (const YAML::Exception&) {
        fail(node[i], path, "expected a number");
      }
      if (!std::isfinite(value) || std::abs(value) > limit) {
        std::ostringstream out;
        out << "component " << i << " out of range [" << -limit << ", " << limit << "]";
        fail(node[i], path, out.str());
      }
      v[static_cast<Eigen::Index>(i)] = value;
    }
    return v;
  }

  Eigen::Vector3d unitAxis(const YAML::Node& parent, const std::string& key, const std::string& field) const {
    const Eigen::Vector3d v = vector(parent, key, field, 1.0);
    const int nonZero = (v.array() != 0.0).count();
    if (nonZero != 1 || std::abs(v.norm() - 1.0) > 1e-9)
      fail(parent[key], field + "." + key, "expected a unit axis: one of [+-1,0,0], [0,+-1,0], [0,0,+-1]");
    return v;
  }

  Eigen::Vector3d direction(const YAML::Node& parent, const std::string& key, const std::string& field) const {
    const Eigen::Vector3d v = vector(parent, key, field, 10.0);
    if (v.norm() < 1e-6) fail(parent[key], field + "." + key, "expected a non-zero direction");
    return v.normalized();
  }

 private:
  std::string source_;
};

hal::Joint jointByName(const Reader& reader, const YAML::Node& node, const std::string& field,
                       const std::string& name) {
  for (std::size_t j = 0; j < hal::kJointCount; ++j) {
    const auto joint = static_cast<hal::Joint>(j);
    if (hal::jointName(joint) == name) return joint;
  }
  reader.fail(node, field, "unknown joint '" + name + "'");
}

JointSpec readJoint(const Reader& reader, const YAML::Node& node, const std::string& field, hal::Joint expected) {
  JointSpec spec;
  const std::string name = reader.text(node, "joint", field);
  spec.joint = jointByName(reader, node["joint"], field + ".joint", name);
  if (spec.joint != expected)
    reader.fail(node["joint"], field + ".joint",
                "expected '" + std::string(hal::jointName(expected)) + "' here (chain order)");
  spec.axis = reader.unitAxis(node, "axis", field);
  constexpr double kPi = std::numbers::pi;
  spec.min = reader.number(node, "min", field, -kPi, kPi);
  spec.max = reader.number(node, "max", field, -kPi, kPi);
  if (spec.max <= spec.min) reader.fail(node["max"], field + ".max", "must be greater than min");
  spec.speed = reader.number(node, "speed", field, 0.1, 50.0);
  spec.offset = reader.vector(node, "offset", field, 500.0);
  return spec;
}

ModelFrame frameByName(const Reader& reader, const YAML::Node& parent, const std::string& field) {
  const std::string name = reader.text(parent, "frame", field);
  static constexpr std::array<const char*, 6> kNames = {"body", "head", "LF", "RF", "LH", "RH"};
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (name == kNames[i]) return static_cast<ModelFrame>(i);
  reader.fail(parent["frame"], field + ".frame", "'" + name + "' is not one of body, head, LF, RF, LH, RH");
}

bool isAxis(const Eigen::Vector3d& axis, int index) { return std::abs(std::abs(axis[index]) - 1.0) < 1e-9; }

void checkLegShape(const Reader& reader, const YAML::Node& node, const std::string& field, const LegSpec& leg) {
  // The closed-form IK (kinematics.cpp) relies on this shape.
  if (!isAxis(leg.joints[0].axis, 1)) reader.fail(node, field + ".joints[0].axis", "the rotator must turn about +-y");
  if (!isAxis(leg.joints[1].axis, 0)) reader.fail(node, field + ".joints[1].axis", "the abductor must turn about +-x");
  if (!isAxis(leg.joints[2].axis, 1)) reader.fail(node, field + ".joints[2].axis", "the knee must turn about +-y");
  if (leg.joints[0].offset.norm() > 1e-9)
    reader.fail(node, field + ".joints[0].offset", "rotator and abductor must share an origin: expected [0, 0, 0]");
  for (std::size_t j = 1; j < 3; ++j) {
    const Eigen::Vector3d& o = leg.joints[j].offset;
    if (std::abs(o.x()) > 1e-9 || std::abs(o.y()) > 1e-9 || o.z() >= -1.0)
      reader.fail(node, field + ".joints[" + std::to_string(j) + "].offset",
                  "segments must run straight down: expected [0, 0, -length] with length >= 1");
  }
}

}  // namespace

double CameraIntrinsics::focalX() const { return 0.5 * width / std::tan(0.5 * fovX); }
double CameraIntrinsics::focalY() const { return 0.5 * height / std::tan(0.5 * fovY); }

const JointSpec& RobotModel::joint(hal::Joint which) const {
  const auto index = static_cast<std::size_t>(which);
  if (index < 3) return head.joints[index];
  return legs[(index - 3) / hal::kJointsPerLeg].joints[(index - 3) % hal::kJointsPerLeg];
}

void RobotModel::clampToLimits(std::array<float, hal::kJointCount>& angles) const {
  for (std::size_t j = 0; j < hal::kJointCount; ++j) {
    const JointSpec& spec = joint(static_cast<hal::Joint>(j));
    angles[j] = std::clamp(angles[j], static_cast<float>(spec.min), static_cast<float>(spec.max));
  }
}

bool RobotModel::withinLimits(const std::array<float, hal::kJointCount>& angles, double tolerance) const {
  for (std::size_t j = 0; j < hal::kJointCount; ++j) {
    const JointSpec& spec = joint(static_cast<hal::Joint>(j));
    const double angle = angles[j];
    if (!(angle >= spec.min - tolerance && angle <= spec.max + tolerance)) return false;
  }
  return true;
}

std::string defaultDataDir() { return TROT_DEFAULT_DATA_DIR; }
std::string defaultRobotModelPath() { return defaultDataDir() + "/robots/ers7.yaml"; }

RobotModel loadRobotModel(const std::string& path) {
  std::string text;
  std::string error;
  if (!readFileCapped(path, kMaxConfigFileBytes, text, error)) throw RobotModelError(error + " (robot model file)");
  return parseRobotModel(text, path);
}

RobotModel parseRobotModel(const std::string& text, const std::string& sourceName) {
  const Reader reader(sourceName);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw RobotModelError(sourceName + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw RobotModelError(sourceName + ":1: expected a map at the top level");
  RobotModel model;
  model.source = sourceName;
  if (reader.text(root, "format", "") != "trot-robot") reader.fail(root["format"], "format", "expected 'trot-robot'");
  const double version = reader.number(root, "version", "", 1, 1);
  (void)version;
  model.name = reader.text(root, "name", "");

  const YAML::Node body = reader.child(root, "body", "");
  model.body.length = reader.number(body, "length", "body", 50, 1000);
  model.body.width = reader.number(body, "width", "body", 50, 1000);
  model.body.height = reader.number(body, "height", "body", 10, 1000);
  model.body.massG = reader.number(body, "mass_g", "body", 10, 20000);

  const YAML::Node legs = reader.child(root, "legs", "");
  if (!legs.IsSequence() || legs.size() != hal::kLegCount)
    reader.fail(legs, "legs", "expected 4 legs in the order LF, RF, LH, RH");
  static constexpr std::array<const char*, 4> kLegNames = {"LF", "RF", "LH", "RH"};
  for (std::size_t l = 0; l < hal::kLegCount; ++l) {
    const std::string field = "legs[" + std::to_string(l) + "]";
    const YAML::Node node = legs[l];
    LegSpec& leg = model.legs[l];
    leg.name = reader.text(node, "name", field);
    if (leg.name != kLegNames[l]) reader.fail(node["name"], field + ".name", std::string("expected ") + kLegNames[l]);
    leg.shoulder = reader.vector(node, "shoulder", field, 500.0);
    const YAML::Node joints = reader.child(node, "joints", field);
    if (!joints.IsSequence() || joints.size() != 3)
      reader.fail(joints, field + ".joints", "expected 3 joints: rotator, abductor, knee");
    for (std::size_t j = 0; j < 3; ++j)
      leg.joints[j] = readJoint(reader, joints[j], field + ".joints[" + std::to_string(j) + "]",
                                static_cast<hal::Joint>(legJointBase(static_cast<Leg>(l)) + j));
    checkLegShape(reader, joints, field, leg);
  }

  const YAML::Node head = reader.child(root, "head", "");
  model.head.neck = reader.vector(head, "neck", "head", 500.0);
  const YAML::Node headJoints = reader.child(head, "joints", "head");
  if (!headJoints.IsSequence() || headJoints.size() != 3)
    reader.fail(headJoints, "head.joints", "expected 3 joints: tilt, pan, nod");
  for (std::size_t j = 0; j < 3; ++j)
    model.head.joints[j] =
        readJoint(reader, headJoints[j], "head.joints[" + std::to_string(j) + "]", static_cast<hal::Joint>(j));
  model.head.camera = reader.vector(head, "camera", "head", 500.0);

  const YAML::Node camera = reader.child(root, "camera", "");
  // The HAL's frame buffers hold up to kMaxCameraWidth x kMaxCameraHeight; YUYV pairs pixels.
  const double width = reader.number(camera, "width", "camera", 8, static_cast<double>(hal::kMaxCameraWidth));
  const double height = reader.number(camera, "height", "camera", 8, static_cast<double>(hal::kMaxCameraHeight));
  if (width != std::floor(width) || std::fmod(width, 2.0) != 0.0)
    reader.fail(camera["width"], "camera.width", "must be an even whole number of pixels (YUYV holds pixel pairs)");
  if (height != std::floor(height)) reader.fail(camera["height"], "camera.height", "must be a whole number of pixels");
  model.camera.width = static_cast<int>(width);
  model.camera.height = static_cast<int>(height);
  constexpr double kDeg = std::numbers::pi / 180.0;
  model.camera.fovX = reader.number(camera, "fov_x_deg", "camera", 1, 179) * kDeg;
  model.camera.fovY = reader.number(camera, "fov_y_deg", "camera", 1, 179) * kDeg;

  const YAML::Node psd = reader.child(root, "psd", "");
  if (!psd.IsSequence()) reader.fail(psd, "psd", "expected a list of sensors");
  for (std::size_t i = 0; i < psd.size(); ++i) {
    const std::string field = "psd[" + std::to_string(i) + "]";
    PsdSpec spec;
    spec.name = reader.text(psd[i], "name", field);
    spec.frame = frameByName(reader, psd[i], field);
    if (spec.frame != ModelFrame::Body && spec.frame != ModelFrame::Head)
      reader.fail(psd[i]["frame"], field + ".frame", "a distance sensor sits on body or head");
    spec.position = reader.vector(psd[i], "position", field, 500.0);
    spec.direction = reader.direction(psd[i], "direction", field);
    spec.minMm = reader.number(psd[i], "min", field, 0, 5000);
    spec.maxMm = reader.number(psd[i], "max", field, 1, 5000);
    if (spec.maxMm <= spec.minMm) reader.fail(psd[i]["max"], field + ".max", "must be greater than min");
    model.psd.push_back(spec);
  }

  const YAML::Node masses = reader.child(root, "masses", "");
  if (!masses.IsSequence() || masses.size() == 0) reader.fail(masses, "masses", "expected a non-empty list");
  for (std::size_t i = 0; i < masses.size(); ++i) {
    const std::string field = "masses[" + std::to_string(i) + "]";
    MassPoint point;
    point.name = reader.text(masses[i], "name", field);
    point.frame = frameByName(reader, masses[i], field);
    point.position = reader.vector(masses[i], "position", field, 500.0);
    point.massG = reader.number(masses[i], "mass_g", field, 0.1, 20000);
    model.masses.push_back(point);
  }
  return model;
}

}  // namespace trot::motion
