// SelfLocator: LandmarkPercepts + LinePointPercepts + odometry (+ GameState) -> RobotPose.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "module_parameters.hpp"
#include "trot/framework/kickoff_plan.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/motion.hpp"
#include "trot/representations/percepts.hpp"
#include "trot/representations/world.hpp"
#include "trot/worldmodel/observation_model.hpp"
#include "trot/worldmodel/self_localisation.hpp"
#include "trot/worldmodel/world_modules.hpp"

namespace trot::worldmodel {
namespace {
class SelfLocator final : public Module {
 public:
  explicit SelfLocator(const ModuleEnvironment& env)
      : field_(loadField(defaultFieldPath())),
        filter_(field_, param::load<LocalisationParams>(env.config), Rng::stream(env.seed, kSelfLocatorStream).next()),
        params_(param::load<SelfLocatorParams>(env.config)) {
    if (params_.kickoffReset) plan_ = loadKickoffPlan(defaultKickoffPath(), field_);
  }
  std::string_view name() const override { return "SelfLocator"; }
  void declare(Declarations& d) const override {
    d.reads<LandmarkPercepts>()
        .reads<LinePointPercepts>()
        .reads<MotionInfo>()
        .reads<FrameInfo>()
        .reads<GameState>()
        .reads<RobotIdentity>()
        .reads<PlayerPercepts>()
        .reads<BallPercept>()
        .reads<TeammateStates>()
        .writes<RobotPose>();
  }
  void run(const ModuleContext& context) override {
    // A penalised robot is carried off and put back by the referee at the halfway line of its own
    // half, on one of the touchlines, facing across the field: a kidnap the GameController
    // announces, so the particles go to those poses instead of being found by resetting (as
    // B-Human's self-locator does on a penalty's return).
    const GameState& game = context.read<GameState>();
    if (params_.penaltyReturnReset && wasPenalized_ && !game.penalized) resetToPenaltyReturn(game);
    wasPenalized_ = game.penalized;
    const bool standing = game.state == GamePhaseState::Initial || game.state == GamePhaseState::Set;
    filter_.setHalfConstraint(params_.ownHalfPrior && game.fromGameController && standing && !game.penalized
                                  ? game.ownGoalSign
                                  : 0.0F,
                              200.0F);
    if (params_.kickoffReset) seedAtKickoffSlot(game, context.read<RobotIdentity>(), context.read<FrameInfo>().time);
    // A robot seen this near is probably touching this one (vision sees the ones in front; the
    // contact lasts a while after it drops out of view).
    const hal::TimeNs now = context.read<FrameInfo>().time;
    for (const PlayerPercept& p : context.read<PlayerPercepts>().players)
      if (params_.contactMm > 0.0F && std::isfinite(p.distanceMm) && p.distanceMm < params_.contactMm)
        lastContact_ = now, seenContact_ = true;
    const bool contact = seenContact_ && now - lastContact_ <= params_.contactHold;
    contactUpdates_ += contact ? 1 : 0;
    filter_.setContact(contact);
    const Pose2& odometry = context.read<MotionInfo>().odometry;
    if (started_) {
      Pose2 delta = relativeMotion(lastOdometry_, odometry);
      delta.x *= params_.odometryScale;
      delta.y *= params_.odometryScale;
      delta.theta *= params_.odometryScale;
      filter_.predict(delta);
    }
    lastOdometry_ = odometry;
    started_ = true;
    if (params_.teamBall) setBallReference(context.read<BallPercept>(), context.read<TeammateStates>(), now);
    filter_.update(context.read<LandmarkPercepts>(), context.read<LinePointPercepts>());
    context.write<RobotPose>() = filter_.estimate();
  }
  std::string_view statsKey() const override { return "self_locator"; }
  std::string statsJson() const override {
    return "{\"rejected_observations\": " + std::to_string(filter_.rejectedObservations()) +
           ", \"penalty_return_resets\": " + std::to_string(penaltyReturns_) +
           ", \"kickoff_seeds\": " + std::to_string(kickoffSeeds_) +
           ", \"contact_updates\": " + std::to_string(contactUpdates_) +
           ", \"team_ball_updates\": " + std::to_string(teamBallUpdates_) +
           ", \"reset_particles\": " + std::to_string(filter_.resetParticles()) +
           ", \"mean_fit\": " + std::to_string(filter_.meanFit()) + "}";
  }

 private:
  // The return poses: both touchlines of the own half (the GameController's packet gives the
  // half; without a GameController, both halves).
  void resetToPenaltyReturn(const GameState& game) {
    const float y = field_.halfWidth() - params_.penaltyReturnInset;
    const float ownSign = game.ownGoalSign;
    std::array<Pose2, 4> poses{};
    int count = 0;
    for (float sign : {ownSign, -ownSign}) {
      if (count == 2 && game.fromGameController) break;
      poses[static_cast<std::size_t>(count++)] = {sign * params_.penaltyReturnX, y, -std::numbers::pi_v<float> / 2.0F};
      poses[static_cast<std::size_t>(count++)] = {sign * params_.penaltyReturnX, -y, std::numbers::pi_v<float> / 2.0F};
    }
    filter_.resetToPlacements(poses.data(), count, 100.0F, 0.15F);
    ++penaltyReturns_;
  }

  // In SET every robot stands at its kick-off slot (it walked there in READY, or the referee put
  // it there): on the way into SET the particles are seeded around the slot of this player
  // (data/kickoff/*.yaml, team frame turned to the own half), and again while in SET when the
  // estimate is more than kickoff_far_mm from it (at most once a second). A share of the old set
  // stays, so the landmarks can still keep a robot that stands elsewhere where it is.
  void seedAtKickoffSlot(const GameState& game, const RobotIdentity& identity, hal::TimeNs now) {
    const bool inSet = game.state == GamePhaseState::Set && game.fromGameController && !game.penalized;
    const bool entering = inSet && !wasInSet_;
    wasInSet_ = inSet;
    if (!inSet) return;
    const Pose2 slot = teamFrameOf(game).pose(plan_.slot(identity.player, game.ourKickOff));
    if (!entering) {
      const Pose2& at = filter_.estimate().pose;
      if (!(params_.kickoffFar > 0.0F) || now - lastSeed_ < 1000 * hal::kNsPerMs ||
          std::hypot(at.x - slot.x, at.y - slot.y) <= params_.kickoffFar)
        return;
    }
    filter_.seedAround(slot, params_.kickoffShare, params_.kickoffSpread, 0.1F);
    lastSeed_ = now;
    ++kickoffSeeds_;
  }

  // The ball seen in this frame, where the teammates that saw it lately and trust their own pose
  // put it on the field: one more observation for the filter (a mirrored or far-off pose puts the
  // ball metres from where the team sees it). Each mate's ball may be off by team_ball_sigma_mm,
  // plus team_ball_sigma_per_s for every second since that mate saw it (the ball rolls), plus a
  // tenth of the mate's distance to it (vision's distance error); the mates' balls are averaged by
  // pose and ball confidence, and their spread adds to the uncertainty.
  void setBallReference(const BallPercept& ball, const TeammateStates& team, hal::TimeNs now) {
    if (!ball.seen || !(ball.distanceMm > 0.0F)) return;
    double w = 0.0, x = 0.0, y = 0.0, xx = 0.0, yy = 0.0, sigma = 0.0;
    for (const Teammate& mate : team.mates) {
      if (mate.fallen || !(mate.poseConfidence >= params_.teamBallConfidence) || !(mate.ballConfidence > 0.0F))
        continue;
      const hal::TimeNs age = mate.ballAgeAt(now);
      if (age > params_.teamBallMaxAge || !std::isfinite(mate.ball.x) || !std::isfinite(mate.ball.y)) continue;
      const float range = std::hypot(mate.ball.x - mate.pose.x, mate.ball.y - mate.pose.y);
      const double weight = static_cast<double>(mate.poseConfidence * mate.ballConfidence);
      w += weight;
      x += weight * static_cast<double>(mate.ball.x);
      y += weight * static_cast<double>(mate.ball.y);
      xx += weight * static_cast<double>(mate.ball.x) * static_cast<double>(mate.ball.x);
      yy += weight * static_cast<double>(mate.ball.y) * static_cast<double>(mate.ball.y);
      sigma += weight *
               static_cast<double>(params_.teamBallSigma + params_.teamBallSigmaPerS * static_cast<float>(age) * 1e-9F +
                                   0.1F * (std::isfinite(range) ? range : 0.0F));
    }
    if (!(w > 0.0)) return;
    const Vec2 mean{static_cast<float>(x / w), static_cast<float>(y / w)};
    const double spread2 = std::max(0.0, xx / w - (x / w) * (x / w)) + std::max(0.0, yy / w - (y / w) * (y / w));
    filter_.setBallReference(mean, static_cast<float>(sigma / w + std::sqrt(spread2)), ball.bearing, ball.distanceMm,
                             ball.distanceSigmaMm);
    ++teamBallUpdates_;
  }

  FieldModel field_;  // before filter_, which refers to it
  SelfLocalisation filter_;
  SelfLocatorParams params_;
  Pose2 lastOdometry_;
  bool started_ = false;
  bool wasPenalized_ = false;
  std::uint64_t penaltyReturns_ = 0;
  KickoffPlan plan_;
  bool wasInSet_ = false;
  hal::TimeNs lastSeed_ = 0;
  std::uint64_t kickoffSeeds_ = 0;
  hal::TimeNs lastContact_ = 0;
  bool seenContact_ = false;
  std::uint64_t contactUpdates_ = 0;
  std::uint64_t teamBallUpdates_ = 0;
};
}  // namespace

std::unique_ptr<Module> makeSelfLocator(const ModuleEnvironment& environment) {
  return std::make_unique<SelfLocator>(environment);
}
}  // namespace trot::worldmodel
