#include "trot/firmware/runtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <spdlog/spdlog.h>
#include <sys/mman.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

#include "trot/build/version.hpp"
#include "trot/firmware/liveness.hpp"
#include "trot/firmware/view_probe.hpp"
#include "trot/framework/serialize.hpp"
#include "trot/representations/audio.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/network.hpp"

namespace trot::firmware {
namespace {
constexpr std::size_t kMaxLogFrameBytes = std::size_t{2} * 1024 * 1024;

}  // namespace

Runtime::Runtime(const Config& config, hal::Backend& backend, RuntimeOptions options)
    : config_(config),
      backend_(backend),
      options_(std::move(options)),
      imageEvery_(static_cast<int>(config.getInt("log.image_every"))),
      cognitionPeriod_(config.getInt("cognition.period_ms") * hal::kNsPerMs),
      motionPeriod_(config.getInt("motion.period_ms") * hal::kNsPerMs),
      cognitionSlack_(config.getInt("cognition.slip_tolerance_us") * hal::kNsPerUs),
      motionSlack_(config.getInt("motion.slip_tolerance_us") * hal::kNsPerUs),
      watchdogTimeout_(config.getInt("motion.watchdog_ms") * hal::kNsPerMs),
      maxDatagramsPerCycle_(static_cast<std::uint64_t>(config.getInt("network.max_datagrams_per_cycle"))) {
  const ModuleEnvironment env{config_, options_.seed, options_.team, options_.player, options_.behaviorsDir};
  cognition_ = std::make_unique<Cognition>(env);
  motion_ = std::make_unique<Pipeline>("motion", makeMotionModules(env), motionInputs(),
                                       config_.getInt("motion.budget_us") * hal::kNsPerUs);
  motion_->start();
  auto& identity = cognition_->blackboard().get<RobotIdentity>();
  identity.team = static_cast<std::uint8_t>(options_.team);
  identity.player = static_cast<std::uint8_t>(options_.player);
  openNetwork();
  if (!options_.logPath.empty()) {
    std::string error;
    if (!log_.open(options_.logPath, kMaxLogFrameBytes, error)) throw std::runtime_error(error);
    writeHeader();
  }
}

Runtime::~Runtime() { log_.close(); }

void Runtime::openNetwork() {
  // The ports this robot listens on; sending needs no setup. A port that cannot be opened is
  // reported and the robot plays on without it (buttons instead of the GameController, no team).
  const auto gameController = static_cast<std::uint16_t>(config_.getInt("network.gamecontroller_port"));
  gameControllerPort_ = gameController;
  const auto team = static_cast<std::uint16_t>(config_.getInt("network.team_port_base") + options_.team);
  for (const auto port : {gameController, team}) {
    std::string error;
    if (!backend_.network().open(port, error))
      spdlog::error("network: cannot listen on UDP port {} ({}); playing on without it", port, error);
  }
}

void Runtime::writeHeader() {
  std::uint8_t* payload = log_.begin(FrameKind::Header);
  ByteWriter out(payload, log_.capacity());
  writeValue(out, kLogFormatVersion);
  writeValue(out, options_.seed);
  writeValue(out, static_cast<std::int32_t>(options_.team));
  writeValue(out, static_cast<std::int32_t>(options_.player));
  auto writeString = [&](std::string_view s) {
    writeValue(out, static_cast<std::uint32_t>(s.size()));
    out.raw(s.data(), s.size());
  };
  writeString(backend_.name());
  writeString(build::gitCommit());
  writeString(options_.configDump);
  log_.finish(out.size());
}

bool Runtime::motionCycle() {
  hal::Clock& clock = backend_.clock();
  if (!backend_.jointSensors().waitFrame(jointFrame_, clock.now() + 2 * motionPeriod_)) {
    ++motion_->loopStats().missedFrames;
    return false;
  }
  const hal::TimeNs costStart = clock.costNow();
  const hal::TimeNs now = clock.now();
  LoopStats& loop = motion_->loopStats();
  if (now - jointFrame_.timestamp > motionSlack_) ++loop.slips;

  Blackboard& bb = motion_->blackboard();
  auto& sensors = bb.get<JointSensorData>();
  sensors.angles = jointFrame_.angles;
  sensors.timestamp = jointFrame_.timestamp;

  auto& input = bb.get<MotionInput>();
  input.fresh = false;
  if (requests_.update() && requests_.readSlot().sequence != lastRequestSequence_) {
    lastRequestSequence_ = requests_.readSlot().sequence;
    lastFreshRequest_ = now;
    input.fresh = true;
  }
  input.request = requests_.readSlot();
  input.requestAge = now - lastFreshRequest_;
  // The watchdog: without fresh requests the robot must not keep walking on a stale command.
  const bool starving = input.requestAge > watchdogTimeout_;
  if (starving && !watchdogActive_) {
    ++watchdogTrips_;
    spdlog::warn("motion watchdog: no fresh request for {} ms; taking the safe stance",
                 input.requestAge / hal::kNsPerMs);
  } else if (!starving && watchdogActive_) {
    spdlog::info("motion watchdog: requests resumed");
  }
  watchdogActive_ = starving;
  if (starving) {
    input.request.kind = MotionKind::SafeStance;
    input.request.walk = {};
  }

  motion_->run(costStart, clock);

  const auto& request = bb.get<JointRequest>();
  hal::JointTargets targets;
  targets.angles = request.angles;
  targets.stiffness = request.stiffness;
  targets.motion = request.motion;
  targets.motionStep = request.motionStep;
  backend_.jointActuators().write(targets);

  MotionFeedback& feedback = feedback_.writeSlot();
  feedback.joints.angles = jointFrame_.angles;
  feedback.joints.timestamp = jointFrame_.timestamp;
  feedback.joints.targets = request.angles;
  feedback.joints.stiffness = request.stiffness;
  feedback.info = bb.get<MotionInfo>();
  feedback.info.watchdogActive = watchdogActive_;
  feedback.info.watchdogTrips = watchdogTrips_;
  feedback_.publish();

  const hal::TimeNs elapsed = clock.costNow() - costStart;
  loop.cycleTime.add(elapsed);
  if (elapsed > motionPeriod_) ++loop.overruns;
  ++loop.cycles;
  motionCycleCount_.fetch_add(1, std::memory_order_relaxed);
  return true;
}

void Runtime::takeAudio(AudioData& audio) {
  audio.blocks.clear();
  while (!audio.blocks.full() && backend_.microphones().read(audioBlock_)) {
    AudioSamples* samples = audio.blocks.emplace();
    samples->samples = audioBlock_.samples;
    samples->timestamp = audioBlock_.timestamp;
    samples->sequence = audioBlock_.sequence;
    if (lastAudioSequence_ != 0 && audioBlock_.sequence > lastAudioSequence_ + 1)
      audio.lostBlocks += audioBlock_.sequence - lastAudioSequence_ - 1;
    lastAudioSequence_ = audioBlock_.sequence;
  }
}

// A flood must not hold the cycle: at most network.max_datagrams_per_cycle are read (the rest
// waits in the sockets, whose buffers the kernel lets overflow), and no port takes more than
// half of the pool, so that a flood on one port leaves room for the other's packets.
void Runtime::drainInbox(NetworkInbox& inbox) {
  inbox.pool.clear();
  inbox.overflowed = 0;
  constexpr std::size_t kPorts = 4;
  std::array<std::uint16_t, kPorts> ports{};
  std::array<std::size_t, kPorts> packets{};
  std::array<std::size_t, kPorts> bytes{};
  const std::size_t packetQuota = inbox.pool.packets.capacity() / 2;
  const std::size_t byteQuota = inbox.pool.bytes.capacity() / 2;
  std::uint64_t read = 0;
  while (read < maxDatagramsPerCycle_ && backend_.network().receive(datagram_)) {
    ++read;
    std::size_t slot = 0;
    while (slot + 1 < kPorts && ports[slot] != datagram_.port && ports[slot] != 0) ++slot;
    ports[slot] = datagram_.port;
    const bool room = packets[slot] < packetQuota && bytes[slot] + datagram_.size <= byteQuota;
    if (!room || !inbox.pool.add(datagram_.port, datagram_.data.data(), datagram_.size, datagram_.truncated,
                                 datagram_.sourceAddress)) {
      ++inbox.overflowed;
      continue;
    }
    ++packets[slot];
    bytes[slot] += datagram_.size;
  }
  inboxStats_.received += read;
  inboxStats_.overflowed += inbox.overflowed;
  if (read == maxDatagramsPerCycle_) ++inboxStats_.capHits;
}

// The receiver obeys one GameController at a time (GameState::lastPacketSource while it is
// heard): its port then takes that source's datagrams only, so a flood from elsewhere cannot
// crowd the real packets out of the socket's buffer.
void Runtime::lockGameControllerPort() {
  const Blackboard& bb = cognition_->blackboard();
  if (!bb.has<GameState>()) return;
  const GameState& game = bb.get<GameState>();
  const std::uint32_t source = game.fromGameController ? game.lastPacketSource : 0;
  if (source == lockedGameController_) return;
  backend_.network().acceptOnlyFrom(gameControllerPort_, source);
  lockedGameController_ = source;
}

bool Runtime::cognitionCycle() {
  hal::Clock& clock = backend_.clock();
  const hal::TimeNs deadline = clock.now() + (backend_.ownsTime() ? 0 : 2 * cognitionPeriod_);
  if (!backend_.camera().waitFrame(frame_, deadline)) {
    if (!backend_.ownsTime()) ++cognition_->pipeline().loopStats().missedFrames;
    return false;
  }
  const hal::TimeNs costStart = clock.costNow();
  const hal::TimeNs now = clock.now();
  LoopStats& loop = cognition_->pipeline().loopStats();
  if (now - frame_.timestamp > cognitionSlack_) ++loop.slips;

  Blackboard& bb = cognition_->blackboard();
  auto& info = bb.get<FrameInfo>();
  info.time = now;
  info.frameTimestamp = frame_.timestamp;
  info.cycle = cognitionCycleCount_.load(std::memory_order_relaxed);
  auto& image = bb.get<CameraImage>();
  image.yuyv = frame_.yuyv;
  image.width = frame_.width;
  image.height = frame_.height;
  image.timestamp = frame_.timestamp;
  image.sequence = frame_.sequence;
  image.recorded = recordsImage(info.cycle);
  feedback_.update();
  bb.get<JointAngles>() = feedback_.readSlot().joints;
  bb.get<MotionInfo>() = feedback_.readSlot().info;
  const hal::ImuSample imu = backend_.imu().read();
  auto& inertial = bb.get<InertialData>();
  inertial.acceleration = imu.acceleration;
  inertial.gyro = imu.gyro;
  const hal::PsdSample psd = backend_.distanceSensors().read();
  auto& distance = bb.get<DistanceData>();
  distance.chestMm = psd.chestMm;
  distance.headMm = psd.headMm;
  distance.chestValid = psd.chestValid;
  distance.headValid = psd.headValid;
  bb.get<ButtonInput>().pressed = backend_.buttons().read().pressed;
  takeAudio(bb.get<AudioData>());
  drainInbox(bb.get<NetworkInbox>());

  cognition_->run(costStart, clock);
  lockGameControllerPort();

  cognition_->stampRequest(++requestSequence_, now);
  requests_.publish(bb.get<MotionRequest>());

  if (bb.has<NetworkOutbox>()) sendPool(bb.get<NetworkOutbox>().pool);
  if (bb.has<GameControllerReturn>()) sendPool(bb.get<GameControllerReturn>().pool);

  logCognitionCycle();
  const hal::TimeNs elapsed = clock.costNow() - costStart;
  loop.cycleTime.add(elapsed);
  if (elapsed > cognitionPeriod_) ++loop.overruns;
  ++loop.cycles;
  if (view_ != nullptr) view_->publish(bb, elapsed);
  cognitionCycleCount_.fetch_add(1, std::memory_order_relaxed);
  return true;
}

void Runtime::logCognitionCycle() {
  if (!log_.isOpen()) return;
  const std::uint64_t cycle = cognitionCycleCount_.load(std::memory_order_relaxed);
  const bool withImage = recordsImage(cycle);
  std::uint8_t* payload = log_.begin(FrameKind::Cognition);
  const std::size_t size = cognition_->encodeCycle(cycle, withImage, payload, log_.capacity());
  if (size > 0) log_.finish(size);
}

bool Runtime::recordsImage(std::uint64_t cycle) const {
  return log_.isOpen() && imageEvery_ > 0 && cycle % static_cast<std::uint64_t>(imageEvery_) == 0;
}

template <class Pool>
void Runtime::sendPool(const Pool& pool) {
  for (const auto& packet : pool.packets) {
    if (packet.peer != 0)
      backend_.network().sendTo(packet.peer, packet.port, pool.data(packet), packet.size);
    else
      backend_.network().send(packet.port, pool.data(packet), packet.size);
  }
}

bool Runtime::runLockstep(std::uint64_t cycles) {
  while (cognitionCycleCount_.load() < cycles) {
    if (!backend_.advance()) return false;
    motionCycle();
    cognitionCycle();
  }
  return true;
}

RealtimeReport Runtime::runRealtime(std::uint64_t cycles, const std::atomic<bool>& stop) {
  RealtimeReport report;
  if (::mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    report.memoryLocked = true;
  } else {
    report.memoryLockError = std::strerror(errno);
    spdlog::warn("real time: memory locking refused ({}); page faults may add latency", report.memoryLockError);
  }
  std::atomic<bool> done{false};
  auto finished = [&] {
    return stop.load() || done.load() || !backend_.alive() || (cycles > 0 && cognitionCycleCount_.load() >= cycles);
  };
  auto raise = [&](int priority) {
    sched_param param{};
    param.sched_priority = priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (rc == 0) return std::string();
    return std::string(std::strerror(rc));
  };
  backend_.start();
  std::string motionError;
  std::thread motionThread([&] {
    motionError = raise(60);
    while (!finished()) motionCycle();
  });
  report.schedFifoError = raise(50);
  {
    LivenessWatchdog liveness(std::chrono::milliseconds(config_.getInt("cognition.liveness_ms")));
    while (!finished()) {
      cognitionCycle();
      liveness.beat(cognitionCycleCount_.load(std::memory_order_relaxed));
    }
  }
  done = true;
  motionThread.join();
  backend_.stop();
  if (report.schedFifoError.empty()) report.schedFifoError = motionError;
  report.schedFifo = report.schedFifoError.empty();
  if (!report.schedFifo)
    spdlog::warn("real time: SCHED_FIFO refused ({}); loops run at normal priority", report.schedFifoError);
  return report;
}

namespace {
nlohmann::json loopJson(const LoopStats& loop, hal::TimeNs period) {
  return {{"period_ms", static_cast<double>(period) / 1e6},
          {"budget_ms", static_cast<double>(loop.period) / 1e6},
          {"cycles", loop.cycles},
          {"slips", loop.slips},
          {"overruns", loop.overruns},
          {"missed_frames", loop.missedFrames},
          {"cycle_us_p50", loop.cycleTime.percentileUs(0.5)},
          {"cycle_us_p99", loop.cycleTime.percentileUs(0.99)},
          {"cycle_us_max", loop.cycleTime.maxUs()}};
}
void addModuleStats(nlohmann::json& j, Pipeline& pipeline) {
  for (const auto& name : pipeline.orderedNames()) {
    const Module* module = pipeline.find(name);
    if (module == nullptr || module->statsKey().empty()) continue;
    const std::string text = module->statsJson();
    j[std::string(module->statsKey())] = nlohmann::json::parse(text.empty() ? "{}" : text, nullptr, false);
  }
}

void addStages(nlohmann::json& stages, const Pipeline& pipeline, const std::string& loop) {
  for (const auto& s : pipeline.stages()) {
    stages[loop + "." + s.name] = {{"loop", loop},
                                   {"budget_us", static_cast<double>(s.budget) / 1e3},
                                   {"runs", s.runs},
                                   {"overruns", s.overruns},
                                   {"slips", s.slips},
                                   {"us_p50", s.duration.percentileUs(0.5)},
                                   {"us_p99", s.duration.percentileUs(0.99)},
                                   {"us_max", s.duration.maxUs()}};
  }
}
}  // namespace

nlohmann::json Runtime::statsJson() {
  nlohmann::json stages = nlohmann::json::object();
  addStages(stages, cognition_->pipeline(), "cognition");
  addStages(stages, *motion_, "motion");
  nlohmann::json j;
  j["backend"] = std::string(backend_.name());
  j["lockstep"] = backend_.ownsTime();
  j["seed"] = options_.seed;
  j["loops"] = {{"cognition", loopJson(cognition_->pipeline().loopStats(), cognitionPeriod_)},
                {"motion", loopJson(motion_->loopStats(), motionPeriod_)}};
  j["stages"] = stages;
  addModuleStats(j, cognition_->pipeline());
  addModuleStats(j, *motion_);
  j["watchdog"] = {
      {"trips", watchdogTrips_}, {"active", watchdogActive_}, {"timeout_ms", watchdogTimeout_ / hal::kNsPerMs}};
  // What a start told to run degraded (--degraded) went without.
  nlohmann::json degraded = nlohmann::json::array();
  if (j.contains("vision") && !j["vision"].value("table_loaded", true)) degraded.push_back("vision: no colour table");
  if (j.contains("motion") && j["motion"].value("motions", 1) == 0) degraded.push_back("motion: no motions");
  j["degraded"] = degraded;
  j["inbox"] = {{"received", inboxStats_.received},
                {"overflowed", inboxStats_.overflowed},
                {"cap_hits", inboxStats_.capHits},
                {"max_per_cycle", maxDatagramsPerCycle_}};
  j["log"] = {{"path", options_.logPath},
              {"frames", log_.framesWritten()},
              {"bytes", log_.bytesWritten()},
              {"failures", log_.failures()}};
  return j;
}

void Runtime::writeStatsToLog() {
  // Timing figures vary from run to run, so they go to the human log, never into the cycle log
  // (which must be byte-identical for one seed).
  spdlog::info("stats: {}", statsJson().dump());
}

}  // namespace trot::firmware
