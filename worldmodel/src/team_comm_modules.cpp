// TeamReceiver (NetworkInbox -> TeammateStates) and TeamSender (own state -> NetworkOutbox).
#include <array>
#include <cmath>

#include "module_parameters.hpp"
#include "trot/representations/behavior.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/network.hpp"
#include "trot/representations/world.hpp"
#include "trot/worldmodel/team_message.hpp"
#include "trot/worldmodel/world_modules.hpp"

namespace trot::worldmodel {
namespace {
class TeamReceiver final : public Module {
 public:
  explicit TeamReceiver(const ModuleEnvironment& env)
      : portBase_(static_cast<int>(env.config.getInt("network.team_port_base"))),
        timeoutNs_(param::load<TeamCommParams>(env.config).mateTimeout) {}
  std::string_view name() const override { return "TeamReceiver"; }
  void declare(Declarations& d) const override {
    d.reads<NetworkInbox>().reads<FrameInfo>().reads<RobotIdentity>().writes<TeammateStates>();
  }
  void run(const ModuleContext& context) override {
    const auto& inbox = context.read<NetworkInbox>();
    const auto& identity = context.read<RobotIdentity>();
    const hal::TimeNs now = context.read<FrameInfo>().time;
    auto& states = context.write<TeammateStates>();
    const int port = portBase_ + identity.team;
    for (const PacketRef& packet : inbox.pool.packets) {
      if (packet.port != port) continue;
      TeamMessage m;
      const TeamMessageStatus status =
          packet.truncated ? TeamMessageStatus::WrongSize : decodeTeamMessage(inbox.pool.data(packet), packet.size, m);
      if (status != TeamMessageStatus::Ok || m.team != identity.team) {
        ++dropped_;
        continue;
      }
      if (m.player == identity.player) continue;  // our own broadcast coming back
      ++accepted_;
      Teammate* mate = nullptr;
      for (auto& existing : states.mates)
        if (existing.player == m.player) mate = &existing;
      if (mate == nullptr) mate = states.mates.emplace();
      if (mate == nullptr) {
        ++dropped_;
        continue;
      }
      mate->player = m.player;
      mate->pose = m.pose;
      mate->poseConfidence = m.poseConfidence;
      mate->ball = m.ball;
      mate->ballConfidence = m.ballValid ? m.ballConfidence : 0.0F;
      mate->ballAge = static_cast<hal::TimeNs>(m.ballAgeMs) * hal::kNsPerMs;
      mate->received = now;
      mate->role = m.role;
      mate->ballDistanceMm = m.modifiedBallDistanceMm;
      mate->fallen = false;  // not on the wire: no module of the firmware knows it yet
    }
    // Drop the silent ones, keeping the order of the rest.
    std::size_t kept = 0;
    for (std::size_t i = 0; i < states.mates.size(); ++i)
      if (now - states.mates[i].received <= timeoutNs_) states.mates[kept++] = states.mates[i];
    states.mates.resize(kept);
  }
  std::string_view statsKey() const override { return "team_receiver"; }
  std::string statsJson() const override {
    return "{\"accepted\": " + std::to_string(accepted_) + ", \"dropped\": " + std::to_string(dropped_) + "}";
  }

 private:
  int portBase_;
  hal::TimeNs timeoutNs_;
  std::uint64_t accepted_ = 0;
  std::uint64_t dropped_ = 0;
};

class TeamSender final : public Module {
 public:
  explicit TeamSender(const ModuleEnvironment& env)
      : portBase_(static_cast<int>(env.config.getInt("network.team_port_base"))),
        periodNs_(param::load<TeamCommParams>(env.config).sendPeriod),
        periodFrames_(static_cast<float>(env.config.getInt("cognition.period_ms")) / 1000.0F) {}
  std::string_view name() const override { return "TeamSender"; }
  void declare(Declarations& d) const override {
    d.reads<RobotPose>().reads<BallModel>().reads<FrameInfo>().reads<RobotIdentity>().writes<NetworkOutbox>();
    // Role, intention and the rest come from the behaviour; a behaviour that writes none of
    // them (the built-in ones) has them sent as "none".
    d.readsIfWritten<TeamMessageFields>();
  }
  void run(const ModuleContext& context) override {
    auto& outbox = context.write<NetworkOutbox>();
    outbox.pool.clear();
    const hal::TimeNs now = context.read<FrameInfo>().time;
    if (sentOnce_ && now - lastSent_ < periodNs_) return;
    const auto& identity = context.read<RobotIdentity>();
    const auto& pose = context.read<RobotPose>();
    const auto& ball = context.read<BallModel>();
    static const TeamMessageFields kNone{};
    const TeamMessageFields* written = context.readIfPresent<TeamMessageFields>();
    const auto& fields = written != nullptr ? *written : kNone;
    TeamMessage m;
    m.team = identity.team;
    m.player = identity.player;
    m.sequence = ++sequence_;
    m.pose = pose.pose;
    m.poseConfidence = pose.confidence;
    m.ballValid = ball.confidence > 0.0F;
    m.ball = ball.fieldPosition;
    // mm per frame in the robot frame -> mm/s in the field frame.
    const float c = std::cos(pose.pose.theta);
    const float s = std::sin(pose.pose.theta);
    m.ballVelocity = {(c * ball.velocity.x - s * ball.velocity.y) / periodFrames_,
                      (s * ball.velocity.x + c * ball.velocity.y) / periodFrames_};
    m.ballAgeMs = static_cast<std::uint32_t>(std::max<hal::TimeNs>(0, ball.age) / hal::kNsPerMs);
    m.ballConfidence = ball.confidence;
    m.role = static_cast<std::uint8_t>(fields.role);
    m.modifiedBallDistanceMm = fields.modifiedBallDistanceMm;
    m.chasing = fields.chasing;
    m.strategy = fields.strategy;
    m.formationPosition = fields.formationPosition;
    m.intention = fields.intention;
    m.kickTarget = fields.kickTarget;
    std::array<std::uint8_t, kTeamMessageSize> bytes{};
    const std::size_t size = encodeTeamMessage(m, bytes.data(), bytes.size());
    if (size > 0 && outbox.pool.add(static_cast<std::uint16_t>(portBase_ + identity.team), bytes.data(), size)) {
      lastSent_ = now;
      sentOnce_ = true;
    }
  }

 private:
  int portBase_;
  hal::TimeNs periodNs_;
  float periodFrames_;  // seconds per frame
  hal::TimeNs lastSent_ = 0;
  bool sentOnce_ = false;
  std::uint16_t sequence_ = 0;
};
}  // namespace

std::unique_ptr<Module> makeTeamReceiver(const ModuleEnvironment& environment) {
  return std::make_unique<TeamReceiver>(environment);
}
std::unique_ptr<Module> makeTeamSender(const ModuleEnvironment& environment) {
  return std::make_unique<TeamSender>(environment);
}
}  // namespace trot::worldmodel
