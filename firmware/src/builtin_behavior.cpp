#include "builtin_behavior.hpp"

#include <cmath>
#include <numbers>

#include "trot/representations/frame.hpp"
#include "trot/representations/motion.hpp"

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
}  // namespace

std::unique_ptr<Module> makeBuiltinBehavior(const ModuleEnvironment& environment) {
  return std::make_unique<BuiltinBehavior>(environment);
}
}  // namespace trot::firmware
