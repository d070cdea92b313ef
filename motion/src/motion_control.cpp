#include "trot/motion/motion_control.hpp"

#include <algorithm>
#include <cmath>

#include "trot/representations/motion.hpp"

namespace trot::motion {
namespace {

using hal::Joint;
using hal::kJointCount;

// ERS-7 class standing pose (rad): legs slightly forward, knees bent, head level.
constexpr std::array<float, kJointCount> kStandPose = {
    0.0F, 0.0F, 0.0F,            // head tilt, pan, nod
    0.35F, 0.10F, 0.80F,         // LF rotator, abductor, knee
    0.35F, 0.10F, 0.80F,         // RF
    -0.55F, 0.10F, 1.00F,        // LH
    -0.55F, 0.10F, 1.00F,        // RH
};
// Safe stance: lying down, knees folded, low stiffness so a fall does not fight the servos.
constexpr std::array<float, kJointCount> kSafePose = {
    -0.3F, 0.0F, 0.0F,
    0.90F, 0.10F, 1.80F,
    0.90F, 0.10F, 1.80F,
    -0.90F, 0.10F, 1.80F,
    -0.90F, 0.10F, 1.80F,
};

class MotionControl final : public Module {
 public:
  explicit MotionControl(const MotionControlParameters& p) : parameters_(p) {}
  std::string_view name() const override { return "MotionControl"; }
  void declare(Declarations& d) const override {
    d.reads<MotionInput>().reads<JointSensorData>().writes<JointRequest>().writes<MotionInfo>();
  }
  void run(const ModuleContext& context) override {
    const auto& input = context.read<MotionInput>();
    const auto& sensors = context.read<JointSensorData>();
    auto& request = context.write<JointRequest>();
    auto& info = context.write<MotionInfo>();
    if (!initialised_) {
      current_ = sensors.angles;
      initialised_ = true;
    }
    const MotionRequest& r = input.request;
    const bool safe = r.kind == MotionKind::SafeStance;
    std::array<float, kJointCount> target = safe ? kSafePose : kStandPose;
    if (!safe && r.head.mode == HeadMode::Angles) {
      target[static_cast<std::size_t>(Joint::HeadTilt)] = r.head.tilt;
      target[static_cast<std::size_t>(Joint::HeadPan)] = r.head.pan;
      target[static_cast<std::size_t>(Joint::HeadNod)] = r.head.nod;
    }
    const float maxStep = parameters_.maxJointSpeedRadPerS * parameters_.stepSeconds;
    for (std::size_t j = 0; j < kJointCount; ++j) {
      current_[j] += std::clamp(target[j] - current_[j], -maxStep, maxStep);
      request.angles[j] = current_[j];
      request.stiffness[j] = safe ? 0.3F : 1.0F;
    }
    info.kind = safe ? MotionKind::SafeStance : MotionKind::Stand;
    info.motionFinished = true;
  }

 private:
  MotionControlParameters parameters_;
  std::array<float, kJointCount> current_{};
  bool initialised_ = false;
};

}  // namespace

std::unique_ptr<Module> makeMotionControl(const MotionControlParameters& parameters) {
  return std::make_unique<MotionControl>(parameters);
}

}  // namespace trot::motion
