#pragma once
// The steps of a `trot match`, from the kick-off placement to the final whistle: failures in
// force, the robots' frames and cycles, the network, the physics and the referee, and what is
// recorded on the way (the track, the heat map, the localisation tally and series).
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include "match_failures.hpp"
#include "match_localization.hpp"
#include "match_observer.hpp"
#include "match_options.hpp"
#include "match_report.hpp"
#include "match_setup.hpp"
#include "match_stepper.hpp"
#include "match_whistle.hpp"
#include "trot/evaluation/receptions.hpp"
#include "trot/evaluation/recorder.hpp"
#include "trot/evaluation/trap_attempts.hpp"
#include "trot/hal/bridge_server.hpp"

namespace trot::tools {

// Wall-clock seconds in the serial parts of the steps (the robots' own are the stepper's).
struct StageClock {
  double physicsS = 0, refereeS = 0, bridgeS = 0;
};

class MatchLoop {
 public:
  MatchLoop(Match& match, const Config& config, const std::vector<FailureSpec>& failures, const MatchOptions& o);
  MatchLoop(const MatchLoop&) = delete;
  MatchLoop& operator=(const MatchLoop&) = delete;

  // Steps until the referee ends the match (or far past the time it should take).
  void run();
  // Called after every step (null: none); set before run().
  void observe(StepObserver* observer) { observer_ = observer; }
  // Ends run() after the current step (a drill that has what it came for).
  void stop() { stopped_ = true; }

  double simTime() const { return simTime_; }
  double wallS() const { return wallS_; }
  const MatchTrack& track() const { return track_; }
  const LocalizationTally& localization() const { return localization_; }
  const evaluation::ReceptionTally& receptions() const { return receptions_; }
  // The receive skill's attempts; only with behavior.trap.in_play (else empty).
  const std::optional<evaluation::TrapAttemptLog>& trapAttempts() const { return trapAttempts_; }
  const RobotStepper& stepper() const { return stepper_; }
  const WhistleReaction& whistleReaction() const { return whistleReaction_; }
  const StageClock& stages() const { return stages_; }
  // The match's metrics per team (summary.json "metrics"), once run() returned.
  const nlohmann::json& metrics() const { return metrics_; }

 private:
  void injectFailures();
  void stepRobots();
  void collectDepartures();
  void stepWorld();
  void record();
  void recordLocalization();
  void recordTrack();
  void recordTrapAttempts();
  void showProgress(double fraction) const;
  void pace() const;

  Match& match_;
  const MatchOptions& o_;
  const std::vector<FailureSpec>& failures_;
  const double dt_;
  MatchTrack track_;
  StageClock stages_;
  RobotStepper stepper_;
  LocalizationTally localization_;
  evaluation::ReceptionTally receptions_;
  std::optional<evaluation::TrapAttemptLog> trapAttempts_;
  std::vector<int> arrivals_;  // receptions_' arrivals per robot at the last step
  LocalizationSeries localizationSeries_;
  WhistleReaction whistleReaction_;
  const std::uint64_t stepsPerFrame_;
  const double maxTime_;
  std::vector<sim::SimBackend*> backends_;
  std::vector<hal::bridge::Departure> departures_;
  bool gameControllerSilent_ = false;
  double simTime_ = 0.0;
  std::uint64_t step_ = 0;
  std::chrono::steady_clock::time_point wallStart_;
  double wallS_ = 0.0;
  evaluation::MatchRecorder recorder_;
  nlohmann::json metrics_;
  StepObserver* observer_ = nullptr;
  bool stopped_ = false;
};

}  // namespace trot::tools
