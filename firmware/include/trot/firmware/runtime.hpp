#pragma once
// The fixed-cycle runtime: the cognition loop (per camera frame) and the motion loop (per joint
// frame) over one HAL backend, exchanging only the latest value through lock-free buffers.
// In lockstep one thread drives both from the backend's clock, so a seed gives one run, bit for
// bit; in real time each loop has its own thread paced by its data.
#include <atomic>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "trot/firmware/cognition.hpp"
#include "trot/firmware/cycle_log.hpp"
#include "trot/framework/latest_value.hpp"
#include "trot/hal/hal.hpp"
#include "trot/representations/audio.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/motion.hpp"
#include "trot/representations/network.hpp"

namespace trot::firmware {

class ViewProbe;

struct RuntimeOptions {
  std::uint64_t seed = 1;
  int team = 1;
  int player = 1;
  std::string logPath;  // binary cycle log; empty: none
  std::string behaviorsDir;
  std::string configDump;  // the effective config, stored in the log header
};

struct RealtimeReport {
  bool schedFifo = false;
  std::string schedFifoError;
  bool memoryLocked = false;
  std::string memoryLockError;
};

class Runtime {
 public:
  Runtime(const Config& config, hal::Backend& backend, RuntimeOptions options);
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  // One motion cycle: waits for a joint frame (up to two periods). False when none came.
  bool motionCycle();
  // One cognition cycle if a camera frame is ready (lockstep) or arrives in time (real time).
  bool cognitionCycle();

  // Lockstep: advance the backend one motion step at a time until `cognitionCycles` have run.
  // False when the backend stopped first (a bridge daemon ended the session or went silent).
  bool runLockstep(std::uint64_t cognitionCycles);
  // Real time: two threads until `cognitionCycles` have run (0: until stop is set).
  RealtimeReport runRealtime(std::uint64_t cognitionCycles, const std::atomic<bool>& stop);

  std::uint64_t cognitionCycles() const { return cognitionCycleCount_; }
  std::uint64_t motionCycles() const { return motionCycleCount_; }
  std::uint64_t watchdogTrips() const { return watchdogTrips_; }
  nlohmann::json statsJson();
  Cognition& cognition() { return *cognition_; }
  Pipeline& motionPipeline() { return *motion_; }
  void writeStatsToLog();
  // A live view: the probe gets a snapshot after every cognition cycle (null: none). Set it
  // before the loops start.
  void attachView(ViewProbe* probe) { view_ = probe; }

 private:
  // Moves the microphones' waiting blocks onto the blackboard, counting the lost ones.
  void takeAudio(AudioData& audio);
  void drainInbox(NetworkInbox& inbox);
  void lockGameControllerPort();
  struct MotionFeedback {
    JointAngles joints;
    MotionInfo info;
  };
  void writeHeader();
  void openNetwork();
  template <class Pool>
  void sendPool(const Pool& pool);
  void logCognitionCycle();
  // Whether this cognition cycle's log frame carries the camera image (log.image_every).
  bool recordsImage(std::uint64_t cycle) const;

  const Config& config_;
  hal::Backend& backend_;
  RuntimeOptions options_;
  std::unique_ptr<Cognition> cognition_;
  std::unique_ptr<Pipeline> motion_;
  LatestValue<MotionRequest> requests_;
  LatestValue<MotionFeedback> feedback_;
  CycleLogWriter log_;
  int imageEvery_ = 1;
  hal::TimeNs cognitionPeriod_;
  hal::TimeNs motionPeriod_;
  hal::TimeNs cognitionSlack_;
  hal::TimeNs motionSlack_;
  hal::TimeNs watchdogTimeout_;
  std::uint64_t maxDatagramsPerCycle_;
  struct InboxStats {
    std::uint64_t received = 0;
    std::uint64_t overflowed = 0;  // read but not kept: the pool or the port's half of it was full
    std::uint64_t capHits = 0;     // cycles that stopped reading at the cap
  } inboxStats_;
  hal::Datagram datagram_{};
  std::uint16_t gameControllerPort_ = 0;
  std::uint32_t lockedGameController_ = 0;  // the source the GameController port is filtered to
  hal::TimeNs lastFreshRequest_ = 0;
  std::uint64_t lastRequestSequence_ = 0;
  std::uint64_t requestSequence_ = 0;
  bool watchdogActive_ = false;
  std::uint64_t watchdogTrips_ = 0;
  std::atomic<std::uint64_t> cognitionCycleCount_{0};
  std::atomic<std::uint64_t> motionCycleCount_{0};
  hal::CameraFrame frame_{};
  hal::AudioBlock audioBlock_{};
  std::uint64_t lastAudioSequence_ = 0;
  hal::JointSensorFrame jointFrame_{};
  ViewProbe* view_ = nullptr;
};

}  // namespace trot::firmware
