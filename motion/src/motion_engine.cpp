#include "trot/motion/motion_engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string_view>

namespace trot::motion {
namespace {

// Lying down with the knees folded: low and stable while nobody is in charge.
constexpr JointArray kSafePose = {
    -0.3F, 0.0F, 0.0F,    // head tilt, pan, nod
    0.90F, 0.10F, 1.80F,  // LF rotator, abductor, knee
    0.90F, 0.10F, 1.80F,  // RF
    -0.90F, 0.10F, 1.80F, // LH
    -0.90F, 0.10F, 1.80F, // RH
};
constexpr float kSafeStiffness = 0.3F;

std::string_view nameOf(const MotionName& name) {
  return {name.data(), strnlen(name.data(), name.size())};
}

HeadAngles headOf(const JointArray& a) { return {a[0], a[1], a[2]}; }

}  // namespace

MotionEngine::MotionEngine(const RobotModel& model, const MotionLibrary& library,
                           const MotionControlParameters& parameters)
    : model_(model),
      library_(library),
      parameters_(parameters),
      walk_(model, parameters.walk),
      legs_(model),
      head_(model, parameters.head),
      stand_(walk_.standPose()),
      safe_(kSafePose) {
  model_.clampToLimits(safe_);
}

void MotionEngine::startReturn() {
  mode_ = Mode::Return;
  returnFrom_ = current_;
  returnStep_ = 0;
  float largest = 0.0F;
  for (std::size_t j = 3; j < hal::kJointCount; ++j) largest = std::max(largest, std::abs(stand_[j] - current_[j]));
  const float perStep = parameters_.maxJointSpeedRadPerS * parameters_.stepSeconds;
  returnSteps_ = std::max(1, static_cast<int>(std::ceil(largest / perStep)));
  walk_.reset();
}

void MotionEngine::walkStep(const MotionRequest& request, bool stopWalking, JointArray& target) {
  const bool walking = request.kind == MotionKind::Walk && !stopWalking;
  walk_.step(walking ? request.walk : Pose2{}, parameters_.stepSeconds, target);
  const BodyPose body = bodyPoseFromFeet(model_, current_);
  HeadAngles head;
  head_.step(request.head, body, parameters_.stepSeconds, headOf(current_), head);
  target[0] = static_cast<float>(head.tilt);
  target[1] = static_cast<float>(head.pan);
  target[2] = static_cast<float>(head.nod);
}

bool MotionEngine::tryStart(const MotionRequest& request) {
  const bool keyframe = request.kind == MotionKind::Keyframe;
  const std::string_view name = nameOf(request.motion);
  const bool rising = keyframe && (!lastWasKeyframe_ || name != nameOf(lastName_));
  lastWasKeyframe_ = keyframe;
  lastName_ = request.motion;
  if (!rising) return false;
  if (mode_ == Mode::Keyframe && !library_.at(static_cast<std::size_t>(motion_)).interruptible) {
    ++stats_.ignoredWhileBusy;
    return false;
  }
  const int index = library_.indexOf(name);
  if (index < 0) {
    ++stats_.unknownMotionRequests;
    return false;
  }
  mode_ = Mode::Keyframe;
  motion_ = index;
  motionStep_ = 0;
  start_ = current_;
  ++stats_.motionsStarted;
  walk_.reset();
  return true;
}

void MotionEngine::step(const MotionRequest& request, const JointArray& sensors, MotionOutput& out) {
  if (!initialised_) {
    current_ = sensors;
    model_.clampToLimits(current_);
    initialised_ = true;
    startReturn();
  }
  // Odometry from what the legs measurably did this step, whatever plays (shots move the body
  // too); in safe stance the robot lies down or is held, and the folding legs move nothing.
  if (mode_ == Mode::Safe || request.kind == MotionKind::SafeStance)
    legs_.reset();
  else
    legs_.update(sensors);
  const bool started = tryStart(request);
  if (!started && mode_ == Mode::Keyframe) {
    const KeyframeMotion& m = library_.at(static_cast<std::size_t>(motion_));
    const bool interrupted = m.interruptible && request.kind != MotionKind::Keyframe;
    if (interrupted || motionStep_ >= m.totalSteps) startReturn();
  }
  if (mode_ != Mode::Keyframe && request.kind == MotionKind::SafeStance) mode_ = Mode::Safe;
  if (mode_ == Mode::Safe && request.kind != MotionKind::SafeStance) startReturn();

  JointArray target = current_;
  out.motion = -1;
  out.motionStep = 0;
  out.motionFinished = true;
  float stiffness = 1.0F;
  float maxStep = 1e9F;  // per joint per step; the servo limit below applies anyway
  switch (mode_) {
    case Mode::Walk: {
      walkStep(request, false, target);
      out.kind = walk_.standing() ? MotionKind::Stand : MotionKind::Walk;
      break;
    }
    case Mode::Keyframe: {
      const KeyframeMotion& m = library_.at(static_cast<std::size_t>(motion_));
      target = m.poseAt(motionStep_, start_);
      out.kind = MotionKind::Keyframe;
      out.motion = motion_;
      out.motionStep = motionStep_;
      out.motionFinished = false;
      ++motionStep_;
      break;
    }
    case Mode::Return: {
      // The legs blend to the stand pose; the head follows its request already.
      walkStep(request, true, target);
      ++returnStep_;
      const float w = std::min(1.0F, static_cast<float>(returnStep_) / static_cast<float>(returnSteps_));
      for (std::size_t j = 3; j < hal::kJointCount; ++j) target[j] = returnFrom_[j] + w * (target[j] - returnFrom_[j]);
      out.kind = MotionKind::Stand;
      if (returnStep_ >= returnSteps_) mode_ = Mode::Walk;
      break;
    }
    case Mode::Safe: {
      target = safe_;
      walk_.reset();
      stiffness = kSafeStiffness;
      maxStep = parameters_.maxJointSpeedRadPerS * parameters_.stepSeconds;
      out.kind = MotionKind::SafeStance;
      break;
    }
  }
  for (std::size_t j = 0; j < hal::kJointCount; ++j) {
    const JointSpec& spec = model_.joint(static_cast<hal::Joint>(j));
    const float servo = static_cast<float>(spec.speed) * parameters_.stepSeconds;
    const float limit = std::min(maxStep, servo);
    float value = std::isfinite(target[j]) ? target[j] : current_[j];
    value = current_[j] + std::clamp(value - current_[j], -limit, limit);
    current_[j] = std::clamp(value, static_cast<float>(spec.min), static_cast<float>(spec.max));
    out.angles[j] = current_[j];
    out.stiffness[j] = stiffness;
  }
}

}  // namespace trot::motion
