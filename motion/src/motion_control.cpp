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
        engine_(model_, library_, p) {}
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
  void declare(Declarations& d) const override {
    d.reads<JointAngles>().reads<InertialData>().writes<CameraPose>();
  }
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
  const WalkParameters w;
  const HeadParameters h;
  s.addString("motion.robot_file", "", {}, "robot model file (empty: data/robots/ers7.yaml of the build)");
  s.addString("motion.motion_dir", "", {}, "folder of *.motion files (empty: data/motions of the build)");
  s.addDouble("motion.walk.step_period_s", w.stepPeriodS, 0.1, 2.0, "trot cycle: each diagonal pair swings once");
  s.addDouble("motion.walk.step_height_mm", w.stepHeightMm, 0.0, 50.0, "swing foot lift");
  s.addDouble("motion.walk.stance_width_mm", w.stanceWidthMm, -20.0, 50.0, "feet outside the shoulders");
  s.addDouble("motion.walk.stance_height_mm", w.stanceHeightMm, 70.0, 135.0, "front shoulders above the ground");
  s.addDouble("motion.walk.hind_raise_mm", w.hindRaiseMm, -20.0, 20.0, "hind shoulders this much higher than the front");
  s.addDouble("motion.walk.max_forward", w.maxForwardMmPerS, 0.0, 500.0, "mm/s cap on forward and backward speed");
  s.addDouble("motion.walk.max_sideways", w.maxSidewaysMmPerS, 0.0, 400.0, "mm/s cap on sideways speed");
  s.addDouble("motion.walk.max_turn", w.maxTurnRadPerS, 0.0, 4.0, "rad/s cap on turning");
  s.addDouble("motion.walk.max_foot_speed", w.maxFootSpeedMmPerS, 50.0, 600.0, "mm/s: combined requests are scaled so no foot is faster");
  s.addDouble("motion.walk.max_accel", w.maxAccelMmPerS2, 50.0, 5000.0, "mm/s^2 acceleration limit per axis");
  s.addDouble("motion.walk.max_turn_accel", w.maxTurnAccelRadPerS2, 0.5, 30.0, "rad/s^2 turning acceleration limit");
  s.addDouble("motion.walk.fade_s", w.fadeS, 0.02, 1.0, "the gait's lift fades in and out over this long");
  s.addDouble("motion.head.max_speed", h.maxSpeedRadPerS, 0.1, 10.0, "rad/s cap on each head joint");
  s.addDouble("motion.head.scan_period_s", h.scanPeriodS, 0.5, 20.0, "period of the ellipse scans");
  s.addDouble("motion.head.scan_pan_amplitude", h.scanPanAmplitude, 0.0, 1.62, "rad, half width of the scans");
  s.addDouble("motion.head.scan_tilt_centre", h.scanTiltCentre, -1.3, 0.05, "rad, tilt at the scans' middle");
  s.addDouble("motion.head.scan_tilt_amplitude", h.scanTiltAmplitude, 0.0, 0.7, "rad, half height of the ellipse");
  s.addDouble("motion.head.ground_tilt", h.groundTilt, -1.31, 0.0, "rad, lowest tilt of the modified ellipse");
  s.addInt("stage.CameraPoseProvider.budget_us", 200, 10, 1000000, "budget of the camera pose stage");
}

MotionControlParameters motionParametersFromConfig(const Config& c) {
  MotionControlParameters p;
  auto f = [&](const char* key) { return static_cast<float>(c.getDouble(key)); };
  p.maxJointSpeedRadPerS = f("motion.max_joint_speed");
  p.stepSeconds = static_cast<float>(c.getInt("motion.period_ms")) / 1000.0F;
  p.robotFile = c.getString("motion.robot_file");
  p.motionDir = c.getString("motion.motion_dir");
  p.walk.stepPeriodS = f("motion.walk.step_period_s");
  p.walk.stepHeightMm = f("motion.walk.step_height_mm");
  p.walk.stanceWidthMm = f("motion.walk.stance_width_mm");
  p.walk.stanceHeightMm = f("motion.walk.stance_height_mm");
  p.walk.hindRaiseMm = f("motion.walk.hind_raise_mm");
  p.walk.maxForwardMmPerS = f("motion.walk.max_forward");
  p.walk.maxSidewaysMmPerS = f("motion.walk.max_sideways");
  p.walk.maxTurnRadPerS = f("motion.walk.max_turn");
  p.walk.maxFootSpeedMmPerS = f("motion.walk.max_foot_speed");
  p.walk.maxAccelMmPerS2 = f("motion.walk.max_accel");
  p.walk.maxTurnAccelRadPerS2 = f("motion.walk.max_turn_accel");
  p.walk.fadeS = f("motion.walk.fade_s");
  p.head.maxSpeedRadPerS = f("motion.head.max_speed");
  p.head.scanPeriodS = f("motion.head.scan_period_s");
  p.head.scanPanAmplitude = f("motion.head.scan_pan_amplitude");
  p.head.scanTiltCentre = f("motion.head.scan_tilt_centre");
  p.head.scanTiltAmplitude = f("motion.head.scan_tilt_amplitude");
  p.head.groundTilt = f("motion.head.ground_tilt");
  return p;
}

std::unique_ptr<Module> makeMotionControl(const MotionControlParameters& parameters) {
  return std::make_unique<MotionControl>(parameters);
}

std::unique_ptr<Module> makeCameraPoseProvider(const MotionControlParameters& parameters) {
  return std::make_unique<CameraPoseProvider>(parameters);
}

}  // namespace trot::motion
