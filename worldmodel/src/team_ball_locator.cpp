// TeamBallLocator: the own ball and the teammates' balls, weighted by confidence and age, into
// one team ball. With no teammates it is the own ball.
#include <algorithm>
#include <cmath>

#include "module_parameters.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/world.hpp"
#include "trot/worldmodel/world_modules.hpp"

namespace trot::worldmodel {
namespace {
class TeamBallLocator final : public Module {
 public:
  explicit TeamBallLocator(const ModuleEnvironment& env) : lostNs_(param::load<BallLocatorParams>(env.config).lost) {}
  std::string_view name() const override { return "TeamBallLocator"; }
  void declare(Declarations& d) const override {
    d.reads<TeammateStates>().reads<BallModel>().reads<RobotPose>().reads<FrameInfo>().writes<TeamBall>();
  }
  void run(const ModuleContext& context) override {
    const hal::TimeNs now = context.read<FrameInfo>().time;
    const auto& own = context.read<BallModel>();
    const auto& pose = context.read<RobotPose>();
    auto& team = context.write<TeamBall>();
    double w = 0, x = 0, y = 0;
    hal::TimeNs youngest = -1;
    std::uint8_t contributors = 0;
    auto add = [&](Vec2 p, float weight, hal::TimeNs age) {
      if (!(weight > 0.0F) || !std::isfinite(p.x) || !std::isfinite(p.y)) return;
      w += weight;
      x += static_cast<double>(weight) * static_cast<double>(p.x);
      y += static_cast<double>(weight) * static_cast<double>(p.y);
      youngest = youngest < 0 ? age : std::min(youngest, age);
      ++contributors;
    };
    // The own ball counts with the own pose's confidence, which places it on the field.
    add(own.fieldPosition, own.confidence * std::max(0.2F, pose.confidence), own.age);
    for (const Teammate& mate : context.read<TeammateStates>().mates) {
      const hal::TimeNs age = mate.ballAgeAt(now);
      const float fade = std::clamp(1.0F - static_cast<float>(age) / static_cast<float>(std::max<hal::TimeNs>(1, lostNs_)), 0.0F, 1.0F);
      add(mate.ball, mate.ballConfidence * mate.poseConfidence * fade, age);
    }
    team.valid = w > 1e-3;
    team.contributors = contributors;
    if (!team.valid) {
      team.confidence = 0.0F;
      return;
    }
    team.position = {static_cast<float>(x / w), static_cast<float>(y / w)};
    const float c = std::cos(pose.pose.theta);
    const float s = std::sin(pose.pose.theta);
    team.velocity = {c * own.velocity.x - s * own.velocity.y, s * own.velocity.x + c * own.velocity.y};
    team.age = youngest;
    team.confidence = static_cast<float>(std::min(1.0, w));
  }

 private:
  hal::TimeNs lostNs_;
};
}  // namespace

std::unique_ptr<Module> makeTeamBallLocator(const ModuleEnvironment& environment) {
  return std::make_unique<TeamBallLocator>(environment);
}
}  // namespace trot::worldmodel
