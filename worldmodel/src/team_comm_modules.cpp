// TeamReceiver (NetworkInbox -> TeammateStates) and TeamSender (own state -> NetworkOutbox).
#include <algorithm>
#include <array>
#include <cmath>

#include "module_parameters.hpp"
#include "trot/representations/behavior.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/network.hpp"
#include "trot/representations/world.hpp"
#include "trot/worldmodel/message_pacer.hpp"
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
        params_(param::load<TeamCommParams>(env.config)),
        pacer_(pacerSettings(params_, env.config.getDouble("gamecontroller.half_s"))),
        periodFrames_(static_cast<float>(env.config.getInt("cognition.period_ms")) / 1000.0F) {}
  std::string_view name() const override { return "TeamSender"; }
  void declare(Declarations& d) const override {
    d.reads<RobotPose>().reads<BallModel>().reads<FrameInfo>().reads<RobotIdentity>().reads<GameState>();
    d.writes<NetworkOutbox>();
    // Role, intention and the rest come from the behaviour; a behaviour that writes none of
    // them (the built-in ones) has them sent as "none".
    d.readsIfWritten<TeamMessageFields>();
  }
  void run(const ModuleContext& context) override {
    auto& outbox = context.write<NetworkOutbox>();
    outbox.pool.clear();
    const hal::TimeNs now = context.read<FrameInfo>().time;
    const auto& ball = context.read<BallModel>();
    static const TeamMessageFields kNone{};
    const TeamMessageFields* written = context.readIfPresent<TeamMessageFields>();
    const auto& fields = written != nullptr ? *written : kNone;
    if (!pacer_.due(now, pacerInput(context.read<GameState>(), isNews(fields, ball)))) return;
    const auto& identity = context.read<RobotIdentity>();
    const auto& pose = context.read<RobotPose>();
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
      pacer_.sent(now);
      lastRole_ = fields.role;
      lastIntention_ = fields.intention;
      lastChasing_ = fields.chasing;
      ballFreshWhenSent_ = fresh(ball);
      ++sent_;
    }
  }

  std::string_view statsKey() const override { return "team_sender"; }
  std::string statsJson() const override { return "{\"sent\": " + std::to_string(sent_) + "}"; }

 private:
  static PacerSettings pacerSettings(const TeamCommParams& p, double halfSeconds) {
    PacerSettings s;
    s.halfSeconds = halfSeconds;
    s.stoppageFactor = p.messageStoppageFactor;
    s.reserveShare = p.messageReserveShare;
    s.minIntervalS = p.messageMinInterval;
    s.withoutBudgetIntervalS = static_cast<double>(p.sendPeriod) * 1e-9;
    return s;
  }

  static PacerInput pacerInput(const GameState& game, bool news) {
    PacerInput in;
    // A GameController that went silent still counts: keep to the budget it last gave.
    in.fromGameController = game.fromGameController || game.packetsAccepted > 0;
    in.countedState = game.state == GamePhaseState::Ready || game.state == GamePhaseState::Set ||
                      game.state == GamePhaseState::Playing;
    in.penalized = game.penalized;
    in.firstHalf = game.firstHalf;
    in.secsRemaining = game.secsRemaining;
    in.budgetLeft = game.messageBudget;
    in.robots = std::max<int>(1, game.playersOnTeam);
    in.event = news;
    return in;
  }

  bool fresh(const BallModel& ball) const { return ball.confidence > 0.0F && ball.age < params_.messageBallLost; }
  // What the team should hear at once: a new role, intention or chaser, or the ball found again.
  bool isNews(const TeamMessageFields& fields, const BallModel& ball) const {
    return fields.role != lastRole_ || fields.intention != lastIntention_ || fields.chasing != lastChasing_ ||
           (fresh(ball) && !ballFreshWhenSent_);
  }

  int portBase_;
  TeamCommParams params_;
  MessagePacer pacer_;
  float periodFrames_;  // seconds per frame
  std::uint16_t sequence_ = 0;
  std::uint64_t sent_ = 0;
  PlayerRole lastRole_ = PlayerRole::None;
  std::uint8_t lastIntention_ = 0;
  bool lastChasing_ = false;
  bool ballFreshWhenSent_ = false;
};
}  // namespace

std::unique_ptr<Module> makeTeamReceiver(const ModuleEnvironment& environment) {
  return std::make_unique<TeamReceiver>(environment);
}
std::unique_ptr<Module> makeTeamSender(const ModuleEnvironment& environment) {
  return std::make_unique<TeamSender>(environment);
}
}  // namespace trot::worldmodel
