#include "health_monitor.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/health.hpp"
#include "trot/representations/world.hpp"

namespace trot::firmware {
namespace {
constexpr float kGravity = 9.81F;

// Consecutive-frame debounce: a condition becomes a fault after `frames` frames in a row and
// clears after as many without it.
struct Debounce {
  int count = 0;
  bool active = false;
  // Returns +1 when the fault starts, -1 when it ends, 0 otherwise.
  int update(bool condition, int frames) {
    count = condition ? std::min(count + 1, frames) : std::max(count - 1, 0);
    if (!active && count >= frames) {
      active = true;
      return 1;
    }
    if (active && count == 0) {
      active = false;
      return -1;
    }
    return 0;
  }
};

// Share of horizontally neighbouring pixels on every fourth row whose Y differs by more than 64:
// a few percent in a camera image, more than half in random bytes.
float wildNeighbourShare(const CameraImage& image) {
  if (image.yuyv == nullptr || image.width < 4 || image.height < 4) return 0.0F;
  int wild = 0;
  int total = 0;
  for (int row = 0; row < image.height; row += 4) {
    const std::uint8_t* p = image.yuyv + static_cast<std::size_t>(row) * image.width * 2;
    for (int x = 0; x + 1 < image.width; x += 2) {
      wild += std::abs(static_cast<int>(p[x * 2]) - static_cast<int>(p[x * 2 + 2])) > 64 ? 1 : 0;
      ++total;
    }
  }
  return total > 0 ? static_cast<float>(wild) / static_cast<float>(total) : 0.0F;
}

enum Fault : std::size_t {
  CameraDark,
  CameraFrozen,
  CameraNoisy,
  Fallen,
  JointStuck,
  GameControllerSilent,
  TeamSilent,
  kFaults
};
constexpr std::array<const char*, kFaults> kFaultNames = {
    "camera_dark", "camera_frozen", "camera_noisy", "fallen", "joint_stuck", "gamecontroller_silent", "team_silent"};

class HealthMonitor final : public Module {
 public:
  explicit HealthMonitor(const ModuleEnvironment& env) : params_(param::load<HealthParameters>(env.config)) {}
  std::string_view name() const override { return "HealthMonitor"; }
  void declare(Declarations& d) const override {
    d.reads<FrameInfo>()
        .reads<CameraImage>()
        .reads<ImageSummary>()
        .reads<InertialData>()
        .reads<JointAngles>()
        .reads<GameState>()
        .reads<TeammateStates>()
        .writes<RobotHealth>();
  }

  void run(const ModuleContext& context) override {
    const auto& frame = context.read<FrameInfo>();
    const auto& summary = context.read<ImageSummary>();
    auto& health = context.write<RobotHealth>();

    const bool dark = summary.meanY < params_.darkY;
    const bool frozen = haveFingerprint_ && summary.fingerprint == lastFingerprint_;
    lastFingerprint_ = summary.fingerprint;
    haveFingerprint_ = true;
    const bool noisy = !dark && wildNeighbourShare(context.read<CameraImage>()) > 0.3F;
    track(CameraDark, dark, params_.cameraFrames, frame.time);
    track(CameraFrozen, frozen && !dark, params_.cameraFrames, frame.time);
    track(CameraNoisy, noisy, params_.cameraFrames, frame.time);
    health.camera = faults_[CameraDark].active     ? CameraHealth::Dark
                    : faults_[CameraFrozen].active ? CameraHealth::Frozen
                    : faults_[CameraNoisy].active  ? CameraHealth::Noisy
                                                   : CameraHealth::Ok;

    const auto& inertial = context.read<InertialData>();
    track(Fallen, inertial.acceleration[2] < 0.5F * kGravity, params_.fallFrames, frame.time);
    health.fallen = faults_[Fallen].active;

    // Joint error, low-passed over about 25 frames (one second at 40 ms).
    const auto& joints = context.read<JointAngles>();
    std::uint16_t stuck = 0;
    for (std::size_t j = 0; j < hal::kJointCount; ++j) {
      const float error = joints.stiffness[j] > 0.5F ? std::abs(joints.targets[j] - joints.angles[j]) : 0.0F;
      meanError_[j] += (error - meanError_[j]) * 0.04F;
      if (meanError_[j] > params_.jointError) stuck = static_cast<std::uint16_t>(stuck | (1U << j));
    }
    if (stuck != 0 && stuck != health.stuckJoints) {
      for (std::size_t j = 0; j < hal::kJointCount; ++j)
        if ((stuck & ~health.stuckJoints & (1U << j)) != 0)
          spdlog::warn("health: joint {} does not follow its target (mean error {:.2f} rad)",
                       hal::jointName(static_cast<hal::Joint>(j)), meanError_[j]);
    }
    track(JointStuck, stuck != 0, 1, frame.time);
    health.stuckJoints = stuck;

    const auto& game = context.read<GameState>();
    if (game.fromGameController) heardGameController_ = true;
    track(GameControllerSilent, heardGameController_ && !game.fromGameController, 1, frame.time);
    health.gameControllerSilent = faults_[GameControllerSilent].active;

    hal::TimeNs newest = 0;
    for (const auto& mate : context.read<TeammateStates>().mates) newest = std::max(newest, mate.received);
    if (newest > 0) heardTeam_ = true;
    track(TeamSilent, heardTeam_ && frame.time - newest > params_.teamSilence, 1, frame.time);
    health.teamSilent = faults_[TeamSilent].active;

    health.faultsStarted = totalStarted_;
  }

  std::string_view statsKey() const override { return "health"; }
  std::string statsJson() const override {
    nlohmann::json j;
    for (std::size_t f = 0; f < kFaults; ++f)
      j[kFaultNames[f]] = {{"started", started_[f]}, {"active", faults_[f].active}};
    return j.dump();
  }

 private:
  void track(Fault fault, bool condition, int frames, hal::TimeNs now) {
    const int change = faults_[fault].update(condition, frames);
    if (change > 0) {
      ++started_[fault];
      ++totalStarted_;
      spdlog::warn("health: {} at t={:.2f} s; playing on", kFaultNames[fault], static_cast<double>(now) * 1e-9);
    } else if (change < 0) {
      spdlog::info("health: {} cleared at t={:.2f} s", kFaultNames[fault], static_cast<double>(now) * 1e-9);
    }
  }

  HealthParameters params_;
  std::array<Debounce, kFaults> faults_{};
  std::array<std::uint32_t, kFaults> started_{};
  std::uint32_t totalStarted_ = 0;
  std::array<float, hal::kJointCount> meanError_{};
  std::uint32_t lastFingerprint_ = 0;
  bool haveFingerprint_ = false;
  bool heardGameController_ = false;
  bool heardTeam_ = false;
};
}  // namespace

std::unique_ptr<Module> makeHealthMonitor(const ModuleEnvironment& environment) {
  return std::make_unique<HealthMonitor>(environment);
}

void declareHealthConfig(ConfigSchema& s) { param::declare<HealthParameters>(s); }
}  // namespace trot::firmware
