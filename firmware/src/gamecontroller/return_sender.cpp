#include "return_sender.hpp"

#include "trot/protocol/gamecontroller.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/health.hpp"
#include "trot/representations/network.hpp"
#include "trot/representations/world.hpp"

namespace trot::firmware {
namespace {
namespace gc = protocol::gc;

class GameControllerReturnSender final : public Module {
 public:
  explicit GameControllerReturnSender(const ModuleEnvironment& env)
      : port_(static_cast<std::uint16_t>(env.config.getInt("network.return_port"))),
        period_(env.config.getInt("gamecontroller.return_period_ms") * hal::kNsPerMs) {}
  std::string_view name() const override { return "GameControllerReturnSender"; }
  void declare(Declarations& d) const override {
    d.reads<FrameInfo>()
        .reads<RobotIdentity>()
        .reads<RobotPose>()
        .reads<BallModel>()
        .reads<RobotHealth>()
        .reads<GameState>()
        .writes<GameControllerReturn>();
  }

  void run(const ModuleContext& context) override {
    auto& out = context.write<GameControllerReturn>();
    out.pool.clear();
    const hal::TimeNs now = context.read<FrameInfo>().time;
    const auto& game = context.read<GameState>();
    // The GameController listens only on its own address: no packet heard, no one to answer.
    if (game.lastPacketSource == 0 || (lastSent_ >= 0 && now - lastSent_ < period_)) return;
    lastSent_ = now;
    const auto& identity = context.read<RobotIdentity>();
    // The SPL frame: +x towards the goal the robot attacks (the team frame).
    const Pose2 pose = teamFrameOf(game).pose(context.read<RobotPose>().pose);
    const auto& ball = context.read<BallModel>();
    gc::ReturnData data;
    data.playerNum = identity.player;
    data.teamNum = identity.team;
    data.fallen = context.read<RobotHealth>().fallen ? 1 : 0;  // the health monitor's one notion of a fall
    data.pose = {pose.x, pose.y, pose.theta};
    data.ballAge = ball.lastSeen > 0 ? static_cast<float>(ball.age) * 1e-9F : -1.0F;
    data.ball = {ball.position.x, ball.position.y};
    gc::encodeReturn(data, bytes_);
    if (out.pool.add(port_, bytes_.data(), bytes_.size(), false, game.lastPacketSource)) ++out.sent;
  }

 private:
  std::uint16_t port_;
  hal::TimeNs period_;
  hal::TimeNs lastSent_ = -1;
  std::array<std::uint8_t, gc::kReturnSize> bytes_{};
};
}  // namespace

std::unique_ptr<Module> makeGameControllerReturnSender(const ModuleEnvironment& environment) {
  return std::make_unique<GameControllerReturnSender>(environment);
}
}  // namespace trot::firmware
