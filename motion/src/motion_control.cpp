#include "trot/motion/motion_control.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "trot/motion/motion_engine.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/motion.hpp"

namespace trot::motion {
namespace {

class MotionControl final : public Module {
 public:
  explicit MotionControl(const MotionControlParameters& p)
      : model_(loadRobotModel(p.robotFile.empty() ? defaultRobotModelPath() : p.robotFile)),
        library_(loadMotionLibrary(p.motionDir.empty() ? defaultMotionDir() : p.motionDir, model_)),
        engine_(model_, library_, p) {
    const std::string dir = p.motionDir.empty() ? defaultMotionDir() : p.motionDir;
    if (library_.motions().empty() && !p.allowNoMotions)
      throw MotionFileError(dir +
                            ":0: the folder holds no .motion file (motion.allow_no_motions=true, or "
                            "trot-firmware --degraded, starts without motions)");
  }
  std::string_view name() const override { return "MotionControl"; }
  void declare(Declarations& d) const override {
    d.reads<MotionInput>().reads<JointSensorData>().writes<JointRequest>().writes<MotionInfo>();
  }
  void run(const ModuleContext& context) override {
    const auto& input = context.read<MotionInput>();
    const auto& sensors = context.read<JointSensorData>();
    auto& request = context.write<JointRequest>();
    auto& info = context.write<MotionInfo>();
    engine_.step(input.request, sensors.angles, output_);
    request.angles = output_.angles;
    request.stiffness = output_.stiffness;
    request.motion.fill('\0');
    info.motion.fill('\0');
    request.motionStep = 0;
    if (output_.motion >= 0) {
      const std::string& n = library_.at(static_cast<std::size_t>(output_.motion)).name;
      std::memcpy(request.motion.data(), n.data(), std::min(n.size(), request.motion.size() - 1));
      info.motion = request.motion;
      request.motionStep = static_cast<std::uint16_t>(output_.motionStep);
    }
    info.kind = output_.kind;
    info.motionFinished = output_.motionFinished;
    info.odometry = engine_.odometry();
  }
  std::string_view statsKey() const override { return "motion"; }
  std::string statsJson() const override {
    const auto& s = engine_.stats();
    std::ostringstream out;
    out << "{\"motions\": " << library_.motions().size() << ", \"started\": " << s.motionsStarted
        << ", \"unknown_requests\": " << s.unknownMotionRequests << ", \"ignored_while_busy\": " << s.ignoredWhileBusy
        << ", \"walk_ik_failures\": " << engine_.walk().ikFailures() << "}";
    return out.str();
  }

 private:
  RobotModel model_;
  MotionLibrary library_;
  MotionEngine engine_;
  MotionOutput output_;
};

// Vision needs where the camera is over the ground. Tilt comes from the accelerometer when it
// reads about 1 g (at rest), otherwise from the plane through the feet.
class CameraPoseProvider final : public Module {
 public:
  explicit CameraPoseProvider(const MotionControlParameters& p)
      : model_(loadRobotModel(p.robotFile.empty() ? defaultRobotModelPath() : p.robotFile)) {}
  std::string_view name() const override { return "CameraPoseProvider"; }
  void declare(Declarations& d) const override { d.reads<JointAngles>().reads<InertialData>().writes<CameraPose>(); }
  void run(const ModuleContext& context) override {
    const auto& joints = context.read<JointAngles>();
    const auto& inertial = context.read<InertialData>();
    auto& pose = context.write<CameraPose>();
    BodyPose body = bodyPoseFromFeet(model_, joints.angles);
    double pitch = 0.0;
    double roll = 0.0;
    if (tiltFromAccelerometer(inertial.acceleration, pitch, roll)) {
      body.pitch = pitch;
      body.roll = roll;
    }
    const Eigen::Isometry3d camera = cameraInGround(model_, joints.angles, body);
    for (int i = 0; i < 3; ++i) {
      pose.translation[static_cast<std::size_t>(i)] = static_cast<float>(camera.translation()[i]);
      for (int j = 0; j < 3; ++j)
        pose.rotation[static_cast<std::size_t>(i * 3 + j)] = static_cast<float>(camera.linear()(i, j));
    }
    pose.valid = joints.timestamp != 0 && std::isfinite(pose.translation[2]);
  }

 private:
  RobotModel model_;
};

}  // namespace

void declareMotionConfig(ConfigSchema& s) {
  param::declare<MotionControlParameters>(s);
  param::declare<WalkParameters>(s);
  param::declare<HeadParameters>(s);
}

MotionControlParameters motionParametersFromConfig(const Config& c) {
  auto p = param::load<MotionControlParameters>(c);
  p.stepSeconds = static_cast<float>(c.getInt("motion.period_ms")) / 1000.0F;
  param::load(c, p.walk);
  param::load(c, p.head);
  return p;
}

std::unique_ptr<Module> makeMotionControl(const MotionControlParameters& parameters) {
  return std::make_unique<MotionControl>(parameters);
}

std::unique_ptr<Module> makeCameraPoseProvider(const MotionControlParameters& parameters) {
  return std::make_unique<CameraPoseProvider>(parameters);
}

}  // namespace trot::motion
