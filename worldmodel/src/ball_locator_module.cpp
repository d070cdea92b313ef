// BallLocator: BallPercept + odometry -> BallModel, through a ball tracker in the robot frame.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "ball_common.hpp"
#include "module_parameters.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/motion.hpp"
#include "trot/representations/percepts.hpp"
#include "trot/representations/world.hpp"
#include "trot/util/rng.hpp"
#include "trot/worldmodel/ball_tracker.hpp"
#include "trot/worldmodel/observation_model.hpp"
#include "trot/worldmodel/world_modules.hpp"

namespace trot::worldmodel {
namespace {
class BallLocator final : public Module {
 public:
  explicit BallLocator(const ModuleEnvironment& env) : BallLocator(env, param::load<BallLocatorParams>(env.config)) {}
  BallLocator(const ModuleEnvironment& env, const BallLocatorParams& p)
      : tracker_(makeBallTracker(p.method, trackerParams(p), Rng::stream(env.seed, kBallLocatorStream).next())),
        periodNs_(std::max<hal::TimeNs>(1, env.config.getInt("cognition.period_ms") * hal::kNsPerMs)),
        lostNs_(p.lost),
        rollDecayPerFrame_(static_cast<float>(std::exp(-p.rollFrictionPerS * static_cast<double>(periodNs_) * 1e-9))),
        rollFriction_(p.rollFrictionPerS > 0.0) {}
  std::string_view name() const override { return "BallLocator"; }
  void declare(Declarations& d) const override {
    d.reads<BallPercept>().reads<MotionInfo>().reads<RobotPose>().reads<FrameInfo>().writes<BallModel>();
  }
  void run(const ModuleContext& context) override {
    const auto& frame = context.read<FrameInfo>();
    const auto& percept = context.read<BallPercept>();
    const Pose2& odometry = context.read<MotionInfo>().odometry;
    if (started_) {
      const Pose2 delta = relativeMotion(lastOdometry_, odometry);
      if (std::isfinite(delta.x) && std::isfinite(delta.y) && std::isfinite(delta.theta)) {
        tracker_->transform(delta);
        rollPosition_ = detail::toNewFrame(rollPosition_, delta);
        rollVelocity_ = detail::rotateToNewFrame(rollVelocity_, delta);
      }
    }
    lastOdometry_ = odometry;
    started_ = true;
    const bool seen = percept.seen && std::isfinite(percept.position.x) && std::isfinite(percept.position.y) &&
                      std::fabs(percept.position.x) < 20000.0F && std::fabs(percept.position.y) < 20000.0F;
    // Frame numbers from the clock, so a dropped camera frame is predicted over, not ignored.
    const std::int64_t frameNumber = frame.time / periodNs_;
    const BallEstimate& estimate = tracker_->update(seen ? &percept.position : nullptr, frameNumber);
    auto& ball = context.write<BallModel>();
    ball.seenThisFrame = seen;
    if (seen) {
      ball.lastSeen = frame.time;
      everSeen_ = true;
    }
    ball.age = everSeen_ ? frame.time - ball.lastSeen : 0;
    if (seen || !rollFriction_ || !rolling_) {
      if (estimate.valid) {
        ball.position = estimate.position;
        ball.velocity = estimate.velocity;
      } else if (seen) {
        ball.position = percept.position;
        ball.velocity = {};
      }
      rolling_ = seen && estimate.valid && detail::finite(estimate.position) && detail::finite(estimate.velocity);
      rollPosition_ = ball.position;
      rollVelocity_ = ball.velocity;
    } else {
      roll(frameNumber - lastFrameNumber_);
      ball.position = rollPosition_;
      ball.velocity = rollVelocity_;
    }
    lastFrameNumber_ = frameNumber;
    const RobotPose& pose = context.read<RobotPose>();
    ball.fieldPosition = toField(pose.pose, ball.position);
    const float fade = everSeen_ ? std::clamp(1.0F - static_cast<float>(ball.age) / static_cast<float>(std::max<hal::TimeNs>(1, lostNs_)), 0.0F, 1.0F) : 0.0F;
    const float seenConfidence = seen && percept.confidence > 0.0F ? std::min(1.0F, percept.confidence) : 1.0F;
    ball.confidence = fade * seenConfidence;
  }

 private:
  static BallTrackerParams trackerParams(const BallLocatorParams& locator) {
    BallTrackerParams p;
    p.samples = locator.samples;
    // Robot frame: the ball can be anywhere on the carpet around the robot.
    p.region = {-6500.0F, 6500.0F, -6500.0F, 6500.0F};
    return p;
  }
  // The trackers predict an unseen ball at constant velocity (the report's model), so a ball lost
  // while rolling ran on for metres past where the carpet stops it. Unseen, the ball slows by the
  // carpet's rolling friction instead, from the last estimate made while it was seen.
  void roll(std::int64_t frames) {
    for (std::int64_t f = 0; f < std::clamp<std::int64_t>(frames, 0, 250); ++f) {
      rollVelocity_ = {rollVelocity_.x * rollDecayPerFrame_, rollVelocity_.y * rollDecayPerFrame_};
      rollPosition_ = {rollPosition_.x + rollVelocity_.x, rollPosition_.y + rollVelocity_.y};
    }
  }
  std::unique_ptr<BallTracker> tracker_;
  hal::TimeNs periodNs_;
  hal::TimeNs lostNs_;
  float rollDecayPerFrame_;
  bool rollFriction_;
  bool rolling_ = false;
  Vec2 rollPosition_;
  Vec2 rollVelocity_;
  std::int64_t lastFrameNumber_ = 0;
  Pose2 lastOdometry_;
  bool started_ = false;
  bool everSeen_ = false;
};
}  // namespace

std::unique_ptr<Module> makeBallLocator(const ModuleEnvironment& environment) {
  return std::make_unique<BallLocator>(environment);
}
}  // namespace trot::worldmodel
