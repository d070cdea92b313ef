// SelfLocator: LandmarkPercepts + LinePointPercepts + odometry -> RobotPose.
#include "trot/firmware/worldmodel/observation_model.hpp"
#include "trot/firmware/worldmodel/self_localisation.hpp"
#include "trot/firmware/worldmodel/world_modules.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/motion.hpp"

namespace trot::worldmodel {
namespace {
class SelfLocator final : public Module {
 public:
  explicit SelfLocator(const firmware::ModuleEnvironment& env)
      : field_(loadField(defaultFieldPath())),
        filter_(field_, params(env), Rng::stream(env.seed, kSelfLocatorStream).next()),
        odometryScale_(static_cast<float>(env.config.getDouble("worldmodel.odometry_scale"))) {}
  std::string_view name() const override { return "SelfLocator"; }
  void declare(Declarations& d) const override {
    d.reads<LandmarkPercepts>().reads<LinePointPercepts>().reads<MotionInfo>().reads<FrameInfo>().writes<RobotPose>();
  }
  void run(const ModuleContext& context) override {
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
    return p;
  }
  FieldModel field_;  // before filter_, which refers to it
  SelfLocalisation filter_;
  float odometryScale_;
  Pose2 lastOdometry_;
  bool started_ = false;
};
}  // namespace

std::unique_ptr<Module> makeSelfLocator(const firmware::ModuleEnvironment& environment) {
  return std::make_unique<SelfLocator>(environment);
}
}  // namespace trot::worldmodel
