#include "trot/behaviors/lua_behavior.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <ctime>
#include <nlohmann/json.hpp>

#include "trot/behaviors/folder_watcher.hpp"
#include "trot/framework/stage_timer.hpp"

namespace trot::behaviors {
namespace {

using Clock = std::chrono::steady_clock;

// The thread's CPU clock is a system call (about 2 us on a virtual machine, four of them a tick),
// so the CPU time of the tick and of its collector step is read on every kCpuSampleEvery-th
// cycle; wall time on every one.
constexpr std::uint64_t kCpuSampleEvery = 8;

std::int64_t threadCpuNs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

template <std::size_t N>
void copyName(std::array<char, N>& to, const std::string& from) {
  to = {};
  std::memcpy(to.data(), from.data(), std::min(from.size(), N - 1));
}

class LuaBehavior final : public Module {
 public:
  explicit LuaBehavior(const LuaBehaviorSettings& settings)
      : settings_(settings),
        rng_(Rng::stream(settings.seed, 0x4C7561)),  // "Lua"
        engines_{std::make_unique<LuaEngine>(settings.limits, &rng_),
                 std::make_unique<LuaEngine>(settings.limits, &rng_)},
        trap_(settings.trap) {
    for (auto& engine : engines_) engine->setTrap(&trap_);
    spec_.searchDirs = {settings.folder};
    spec_.entry = settings.folder + "/" + settings.entry;
    spec_.root = settings.root;
    lastError_.reserve(1024);
  }
  ~LuaBehavior() override {
    // For match figures: the tick times of every in-process robot (behavior.lua.log_stats_at_exit).
    if (settings_.logStatsAtExit)
      spdlog::warn("lua stats at exit (team {} player {}): {}", team_, player_, statsJson());
  }
  LuaBehavior(const LuaBehavior&) = delete;
  LuaBehavior& operator=(const LuaBehavior&) = delete;

  std::string_view name() const override { return "LuaBehavior"; }

  void declare(Declarations& d) const override {
    d.reads<FrameInfo>()
        .writes<MotionRequest>()
        .writes<TeamMessageFields>()
        .writes<LedRequest>()
        .writes<BehaviorStatus>()
        .writes<BehaviorReport>();
    // Without a world model (tests, a bare loop) the script sees defaults.
    d.readsIfWritten<MotionInfo>()
        .readsIfWritten<DistanceData>()
        .readsIfWritten<RobotIdentity>()
        .readsIfWritten<GameState>()
        .readsIfWritten<RobotPose>()
        .readsIfWritten<BallModel>()
        .readsIfWritten<TeamBall>()
        .readsIfWritten<TeammateStates>()
        .readsIfWritten<PlayerPercepts>();
  }

  void start(Blackboard& /*blackboard*/) override {
    trap_.load();
    if (!trap_.learned()) spdlog::error("trap weights refused, the hand-timed trap plays: {}", trap_.error());
    if (settings_.hotReload) watcher_ = std::make_unique<FolderWatcher>(settings_.folder);
    if (!active().load(spec_)) {
      ++reloadFailures_;
      report(active().error(), 0, "loading the behaviours failed");
    }
  }

  void run(const ModuleContext& context) override {
    const auto& frame = context.read<FrameInfo>();
    world_.frame = &frame;
    world_.motion = context.readIfPresent<MotionInfo>();
    world_.distance = context.readIfPresent<DistanceData>();
    world_.identity = context.readIfPresent<RobotIdentity>();
    if (world_.identity != nullptr) {
      team_ = world_.identity->team;
      player_ = world_.identity->player;
    }
    world_.game = context.readIfPresent<GameState>();
    world_.pose = context.readIfPresent<RobotPose>();
    world_.ball = context.readIfPresent<BallModel>();
    world_.teamBall = context.readIfPresent<TeamBall>();
    world_.mates = context.readIfPresent<TeammateStates>();
    world_.players = context.readIfPresent<PlayerPercepts>();
    world_.role = requests_.team.role;

    const bool sampleCpu = cycles_++ % kCpuSampleEvery == 0;
    const Clock::time_point t0 = Clock::now();
    const std::int64_t cpu0 = sampleCpu ? threadCpuNs() : 0;
    bool ok = false;
    bool ticked = false;
    if (watcher_ != nullptr && watcher_->poll()) {
      // New code: build it beside the running one, and let its first tick (against this cycle's
      // world) be the smoke test; only if both succeed does it replace the old code.
      LuaEngine& fresh = standby();
      if (fresh.load(spec_, active().loaded() ? &active() : nullptr) && fresh.tick(world_, requests_)) {
        std::swap(engines_[0], engines_[1]);
        standby().close();
        ++reloads_;
        ok = true;
        ticked = true;
        lastReloadUs_ = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
        maxReloadUs_ = std::max(maxReloadUs_, lastReloadUs_);
        spdlog::info("lua: reloaded {} in {:.0f} us", settings_.folder, lastReloadUs_);
      } else {
        ++reloadFailures_;
        if (fresh.error().budget) ++budgetAborts_;
        report(fresh.error(), frame.time, "reload rejected, old code keeps running");
        fresh.close();
      }
    }
    if (!ticked) {
      ok = active().tick(world_, requests_);
      lastTickNs_ = std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0).count();
      tickTime_.add(lastTickNs_);
      if (sampleCpu) tickCpu_.add(threadCpuNs() - cpu0);
      if (!ok && active().loaded()) {
        ++errors_;
        if (active().error().budget) ++budgetAborts_;
        report(active().error(), frame.time, "tick failed, safe behaviour");
      }
    }
    // The collector's step for this tick's garbage, after the tick and timed apart (the GC pause).
    const Clock::time_point g0 = Clock::now();
    const std::int64_t gcCpu0 = sampleCpu ? threadCpuNs() : 0;
    active().collectStep();
    gcTime_.add(std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - g0).count());
    if (sampleCpu) gcCpu_.add(threadCpuNs() - gcCpu0);
    write(context, ok);
    writeReport(context.write<BehaviorReport>());
  }

  std::string_view statsKey() const override { return "lua"; }
  std::string statsJson() const override {
    nlohmann::json j = {{"reloads", reloads_},
                        {"reload_failures", reloadFailures_},
                        {"errors", errors_},
                        {"budget_aborts", budgetAborts_},
                        {"last_error", lastError_},
                        {"last_error_file", lastErrorFile_},
                        {"last_error_line", lastErrorLine_},
                        {"ticks", tickTime_.count()},
                        {"reload_us_last", lastReloadUs_},
                        {"reload_us_max", maxReloadUs_},
                        {"heap_kib_peak", static_cast<double>(active().heap().peak()) / 1024.0},
                        {"folder", settings_.folder},
                        {"running", active().running()},
                        {"trap_timing", trap_.timing()},
                        {"trap_weights", trap_.settings().weightsPath},
                        {"trap_weights_error", trap_.error()}};
    // <prefix>_p50, _p99, _max, in µs.
    auto latency = [&j](const std::string& prefix, const LatencyHistogram& h) {
      j[prefix + "_p50"] = h.percentileUs(0.50);
      j[prefix + "_p99"] = h.percentileUs(0.99);
      j[prefix + "_max"] = h.maxUs();
    };
    latency("tick_us", tickTime_);
    latency("tick_cpu_us", tickCpu_);
    latency("gc_us", gcTime_);
    latency("gc_cpu_us", gcCpu_);
    return j.dump();
  }

 private:
  LuaEngine& active() const { return *engines_[0]; }
  LuaEngine& standby() const { return *engines_[1]; }

  void write(const ModuleContext& context, bool ok) {
    auto& motion = context.write<MotionRequest>();
    auto& status = context.write<BehaviorStatus>();
    if (ok) {
      motion.kind = requests_.motionSet ? requests_.kind : MotionKind::Stand;
      motion.walk = requests_.motionSet ? requests_.walk : Pose2{};
      motion.motion = requests_.motion;
      if (requests_.headSet) motion.head = requests_.head;  // the head keeps its last request
      auto& message = context.write<TeamMessageFields>();
      message = requests_.team;
      message.kickTarget = teamFrameOf(world_).point(requests_.team.kickTarget);  // back to the field frame
      auto& leds = context.write<LedRequest>();
      for (std::size_t i = 0; i < kLedCount; ++i)
        if (requests_.ledSet.test(i)) leds.leds[i] = requests_.leds.leds[i];
      for (const TextLine& line : requests_.logs) {
        const auto level = line.level == 0   ? spdlog::level::info
                           : line.level == 1 ? spdlog::level::warn
                                             : spdlog::level::err;
        spdlog::log(level, "lua: {}", line.view());
      }
      copyName(status.behavior, active().running());
      copyName(status.state, active().state());
    } else {
      // The safe behaviour: stand and look for the ball, until a tick succeeds again.
      motion.kind = MotionKind::Stand;
      motion.walk = {};
      motion.motion = {};
      motion.head = {};
      motion.head.mode = HeadMode::Scan;
      motion.head.scanPattern = 0;
      copyName(status.behavior, std::string("safe"));
      status.state = {};
    }
    status.safeMode = !ok;
    status.errors = errors_ + reloadFailures_;
  }

  // Copies the error texts only when a new error came, so a quiet tick costs a few stores.
  void writeReport(BehaviorReport& out) const {
    copyName(out.path, active().running());
    copyName(out.state, active().state());
    out.reloads = reloads_;
    out.reloadFailures = reloadFailures_;
    out.tickErrors = errors_;
    out.tickUs = static_cast<float>(lastTickNs_) / 1000.0F;
    if (out.errorCount == reported_) return;
    out.errorCount = reported_;
    copyName(out.errorFile, lastErrorFile_);
    out.errorLine = lastErrorLine_;
    copyName(out.errorText, lastError_);
  }

  void report(const ScriptError& error, hal::TimeNs now, const char* what) {
    ++reported_;
    lastError_ = error.text();
    lastErrorFile_ = error.file;
    lastErrorLine_ = error.line;
    const double t = static_cast<double>(now) * 1e-9;
    if (loggedOnce_ && t - lastLogS_ < settings_.errorLogIntervalS) {
      ++suppressed_;
      return;
    }
    spdlog::error("lua: {} ({} similar suppressed): {}", what, suppressed_, lastError_);
    suppressed_ = 0;
    lastLogS_ = t;
    loggedOnce_ = true;
  }

  LuaBehaviorSettings settings_;
  Rng rng_;
  std::array<std::unique_ptr<LuaEngine>, 2> engines_;
  TrapPlay trap_;
  LoadSpec spec_;
  std::unique_ptr<FolderWatcher> watcher_;
  WorldInput world_;
  Requests requests_;
  LatencyHistogram tickTime_;  // wall (steady clock): includes preemption on a loaded host
  LatencyHistogram tickCpu_;   // the tick's own thread CPU time, every kCpuSampleEvery-th cycle
  LatencyHistogram gcTime_;    // the collector's step after each tick, wall
  LatencyHistogram gcCpu_;     // and thread CPU time, sampled as tickCpu_
  std::uint64_t cycles_ = 0;
  int team_ = 0;
  int player_ = 0;
  std::uint64_t reloads_ = 0;
  std::uint64_t reloadFailures_ = 0;
  std::uint64_t errors_ = 0;
  std::uint64_t budgetAborts_ = 0;
  std::uint64_t suppressed_ = 0;
  std::uint64_t reported_ = 0;
  std::int64_t lastTickNs_ = 0;
  std::string lastError_;
  std::string lastErrorFile_;
  int lastErrorLine_ = 0;
  double lastLogS_ = 0.0;
  bool loggedOnce_ = false;
  double lastReloadUs_ = 0.0;
  double maxReloadUs_ = 0.0;
};

}  // namespace

std::unique_ptr<Module> makeLuaBehavior(const LuaBehaviorSettings& settings) {
  return std::make_unique<LuaBehavior>(settings);
}

}  // namespace trot::behaviors
