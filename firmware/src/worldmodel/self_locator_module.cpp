// SelfLocator: LandmarkPercepts + LinePointPercepts + odometry (+ GameState) -> RobotPose.
#include <array>
#include <numbers>

#include "trot/firmware/worldmodel/observation_model.hpp"
#include "trot/firmware/worldmodel/self_localisation.hpp"
#include "trot/firmware/worldmodel/world_modules.hpp"
#include "trot/protocol/gamecontroller.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/motion.hpp"

namespace trot::worldmodel {
namespace {
class SelfLocator final : public Module {
 public:
  explicit SelfLocator(const firmware::ModuleEnvironment& env)
      : field_(loadField(defaultFieldPath())),
        filter_(field_, params(env), Rng::stream(env.seed, kSelfLocatorStream).next()),
        odometryScale_(static_cast<float>(env.config.getDouble("worldmodel.odometry_scale"))),
        penaltyReturnReset_(env.config.getBool("worldmodel.penalty_return_reset")),
        ownHalfPrior_(env.config.getBool("worldmodel.own_half_prior")),
        penaltyReturnX_(static_cast<float>(env.config.getDouble("worldmodel.penalty_return_x_mm"))),
        penaltyReturnInset_(static_cast<float>(env.config.getDouble("worldmodel.penalty_return_inset_mm"))) {}
  std::string_view name() const override { return "SelfLocator"; }
  void declare(Declarations& d) const override {
    d.reads<LandmarkPercepts>()
        .reads<LinePointPercepts>()
        .reads<MotionInfo>()
        .reads<FrameInfo>()
        .reads<GameState>()
        .writes<RobotPose>();
  }
  void run(const ModuleContext& context) override {
    // A penalised robot is carried off and put back by the referee at the halfway line of its own
    // half, on one of the touchlines, facing across the field: a kidnap the GameController
    // announces, so the particles go to those poses instead of being found by resetting (as
    // B-Human's self-locator does on a penalty's return).
    const GameState& game = context.read<GameState>();
    if (penaltyReturnReset_ && wasPenalized_ && !game.penalized) resetToPenaltyReturn(game);
    wasPenalized_ = game.penalized;
    const bool standing = game.state == GamePhaseState::Initial || game.state == GamePhaseState::Set;
    filter_.setHalfConstraint(ownHalfPrior_ && game.fromGameController && standing && !game.penalized
                                  ? static_cast<float>(protocol::gc::ownGoalSign(game.ourColour))
                                  : 0.0F,
                              200.0F);
    const Pose2& odometry = context.read<MotionInfo>().odometry;
    if (started_) {
      Pose2 delta = relativeMotion(lastOdometry_, odometry);
      delta.x *= odometryScale_;
      delta.y *= odometryScale_;
      delta.theta *= odometryScale_;
      filter_.predict(delta);
    }
    lastOdometry_ = odometry;
    started_ = true;
    filter_.update(context.read<LandmarkPercepts>(), context.read<LinePointPercepts>());
    context.write<RobotPose>() = filter_.estimate();
  }
  std::string_view statsKey() const override { return "self_locator"; }
  std::string statsJson() const override {
    return "{\"rejected_observations\": " + std::to_string(filter_.rejectedObservations()) +
           ", \"penalty_return_resets\": " + std::to_string(penaltyReturns_) +
           ", \"reset_particles\": " + std::to_string(filter_.resetParticles()) +
           ", \"mean_fit\": " + std::to_string(filter_.meanFit()) + "}";
  }

 private:
  static LocalisationParams params(const firmware::ModuleEnvironment& env) {
    LocalisationParams p;
    p.particles = static_cast<int>(env.config.getInt("worldmodel.particles"));
    p.transNoisePerMm = static_cast<float>(env.config.getDouble("worldmodel.odometry_trans_noise"));
    p.rotNoisePerRad = static_cast<float>(env.config.getDouble("worldmodel.odometry_rot_noise"));
    p.linePointMaxRange = static_cast<float>(env.config.getDouble("worldmodel.line_point_max_range_mm"));
    p.linePointSigma = static_cast<float>(env.config.getDouble("worldmodel.line_point_sigma_mm"));
    p.linePointSigmaPerMm = static_cast<float>(env.config.getDouble("worldmodel.line_point_sigma_per_mm"));
    p.pairMemory = static_cast<int>(env.config.getInt("worldmodel.pair_memory"));
    p.pairInject = static_cast<float>(env.config.getDouble("worldmodel.pair_inject"));
    p.linePointsWorth = static_cast<float>(env.config.getDouble("worldmodel.line_points_worth"));
    p.resetFitThreshold = static_cast<float>(env.config.getDouble("worldmodel.reset_fit_threshold"));
    p.resetFitSmoothing = static_cast<float>(env.config.getDouble("worldmodel.reset_fit_smoothing"));
    p.goalWidthSigma = static_cast<float>(env.config.getDouble("worldmodel.goal_width_sigma"));
    return p;
  }
  // The return poses: both touchlines of the own half (the GameController's colour gives the
  // half; without a GameController, both halves).
  void resetToPenaltyReturn(const GameState& game) {
    const float y = field_.halfWidth() - penaltyReturnInset_;
    const float ownSign = static_cast<float>(protocol::gc::ownGoalSign(game.ourColour));
    std::array<Pose2, 4> poses{};
    int count = 0;
    for (float sign : {ownSign, -ownSign}) {
      if (count == 2 && game.fromGameController) break;
      poses[static_cast<std::size_t>(count++)] = {sign * penaltyReturnX_, y, -std::numbers::pi_v<float> / 2.0F};
      poses[static_cast<std::size_t>(count++)] = {sign * penaltyReturnX_, -y, std::numbers::pi_v<float> / 2.0F};
    }
    filter_.resetToPlacements(poses.data(), count, 100.0F, 0.15F);
    ++penaltyReturns_;
  }

  FieldModel field_;  // before filter_, which refers to it
  SelfLocalisation filter_;
  float odometryScale_;
  bool penaltyReturnReset_;
  bool ownHalfPrior_;
  float penaltyReturnX_;
  float penaltyReturnInset_;
  Pose2 lastOdometry_;
  bool started_ = false;
  bool wasPenalized_ = false;
  std::uint64_t penaltyReturns_ = 0;
};
}  // namespace

std::unique_ptr<Module> makeSelfLocator(const firmware::ModuleEnvironment& environment) {
  return std::make_unique<SelfLocator>(environment);
}
}  // namespace trot::worldmodel
