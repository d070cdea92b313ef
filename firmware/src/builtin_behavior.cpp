#include "builtin_behavior.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <numbers>

#include "trot/motion/shot_selection.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/motion.hpp"
#include "trot/representations/world.hpp"

namespace trot::firmware {
namespace {
class BuiltinBehavior final : public Module {
 public:
  explicit BuiltinBehavior(const ModuleEnvironment& env)
      : periodS_(env.config.getDouble("behavior.head_scan_period_s")),
        amplitude_(env.config.getDouble("behavior.head_scan_amplitude")) {}
  std::string_view name() const override { return "BuiltinBehavior"; }
  void declare(Declarations& d) const override {
    d.reads<FrameInfo>().writes<MotionRequest>();
  }
  void run(const ModuleContext& context) override {
    const auto& frame = context.read<FrameInfo>();
    auto& request = context.write<MotionRequest>();
    const double t = static_cast<double>(frame.time) * 1e-9;
    request.kind = MotionKind::Stand;
    request.walk = {};
    request.head.mode = HeadMode::Angles;
    request.head.pan = static_cast<float>(amplitude_ * std::sin(2.0 * std::numbers::pi * t / periodS_));
    request.head.tilt = -0.2F;
    request.head.nod = 0.0F;
  }

 private:
  double periodS_;
  double amplitude_;
};

// The trivial chaser (the opponent the Lua team is measured against): every field robot goes
// straight for the ball it sees, and when the ball lies in one of the shootable areas it plays
// the area shot whose direction is nearest the opponent goal (its team's, from the GameController
// colour). No roles, no team messages, no
// positioning; player 1 is no goalie either. It only searches by turning on the spot.
class ChaserBehavior final : public Module {
 public:
  explicit ChaserBehavior(const ModuleEnvironment&) {}
  std::string_view name() const override { return "ChaserBehavior"; }
  void declare(Declarations& d) const override {
    d.reads<FrameInfo>().reads<BallModel>().reads<RobotPose>().reads<GameState>().reads<MotionInfo>().writes<MotionRequest>();
  }
  void run(const ModuleContext& context) override {
    const auto& ball = context.read<BallModel>();
    const auto& pose = context.read<RobotPose>().pose;
    const auto& game = context.read<GameState>();
    const auto& info = context.read<MotionInfo>();
    auto& request = context.write<MotionRequest>();
    request.walk = {};
    request.head.mode = HeadMode::Scan;
    request.head.scanPattern = 0;
    if (game.state != GamePhaseState::Playing || game.penalized) {
      request.kind = MotionKind::Stand;
      kicking_ = false;
      return;
    }
    // A shot runs to its end; keep asking for it until the motion reports it finished.
    if (kicking_) {
      if (info.kind == MotionKind::Keyframe && !info.motionFinished) {
        request.kind = MotionKind::Keyframe;
        request.motion = shot_;
        return;
      }
      if (++kickWait_ < 3 && info.kind != MotionKind::Keyframe) {  // not started yet
        request.kind = MotionKind::Keyframe;
        request.motion = shot_;
        return;
      }
      kicking_ = false;
      request.kind = MotionKind::Stand;  // one cycle of something else: the next shot is a new request
      return;
    }
    const bool known = ball.confidence > 0.0F && ball.age < 1500 * hal::kNsPerMs;
    if (!known) {
      request.kind = MotionKind::Walk;
      request.walk = {0.0F, 0.0F, 0.8F};
      return;
    }
    request.head.mode = HeadMode::LookAtRobotPoint;
    request.head.target = ball.position;
    const float bx = ball.position.x, by = ball.position.y;
    const Vec2 goal = teamFrameOf(game).point({2700.0F, 0.0F});  // the goal it attacks, on the field
    const float goalX = goal.x - pose.x, goalY = goal.y - pose.y;
    const float c = std::cos(pose.theta), s = std::sin(pose.theta);
    const float goalDirection = std::atan2(-s * goalX + c * goalY, c * goalX + s * goalY);
    if (ball.seenThisFrame && motion::shotArea(ball.position).has_value()) {
      const motion::ShotArea area = *motion::shotArea(ball.position);
      const motion::ShotDirection direction = motion::nearestDirection(goalDirection);
      shot_.fill('\0');
      std::size_t n = 0;
      auto append = [&](std::string_view part) {
        for (char ch : part)
          if (n + 1 < shot_.size()) shot_[n++] = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      };
      append("shot_");
      append(motion::areaName(area));
      append("_");
      append(motion::directionName(direction));
      kicking_ = true;
      kickWait_ = 0;
      request.kind = MotionKind::Keyframe;
      request.motion = shot_;
      return;
    }
    // Walk at the ball: turn towards it, go forward when roughly facing it, side-step when close.
    const float bearing = std::atan2(by, bx);
    const float distance = std::hypot(bx, by);
    request.kind = MotionKind::Walk;
    request.walk.theta = std::clamp(1.8F * bearing, -1.5F, 1.5F);
    const float ahead = std::abs(bearing) < 0.6F ? std::clamp(1.2F * (bx - 170.0F), -100.0F, 250.0F) : 0.0F;
    request.walk.x = ahead;
    request.walk.y = distance < 500.0F ? std::clamp(2.0F * by, -150.0F, 150.0F) : 0.0F;
  }

 private:
  MotionName shot_{};
  bool kicking_ = false;
  int kickWait_ = 0;
};
}  // namespace

std::unique_ptr<Module> makeChaserBehavior(const ModuleEnvironment& environment) {
  return std::make_unique<ChaserBehavior>(environment);
}

std::unique_ptr<Module> makeBuiltinBehavior(const ModuleEnvironment& environment) {
  return std::make_unique<BuiltinBehavior>(environment);
}
}  // namespace trot::firmware
