#pragma once
// The view of a finished `trot match` from its output folder: track.csv (the true ball and
// robots every 100 ms), localization.csv (what each in-process robot believed, the referee's
// state, penalties and falls), summary.json (teams, seed, goals) and every robot's cycle log the
// folder holds (red1.log, blue3.log, ...: `trot match --robot-logs all`), which adds what that
// robot believed of the ball, its behaviour and state, its team messages, its percepts and its
// camera. A track without the match-time and score columns gets them from the referee's state
// and the goals (to 100 ms). Plays at the controls' speed from where the time slider put it.
#include <array>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "trot/framework/field_model.hpp"
#include "trot/view/robot_log_replay.hpp"
#include "trot/view/source.hpp"

namespace trot::view {

struct ReplayBelief {
  bool present = false;
  double x = 0.0, y = 0.0, theta = 0.0, confidence = 0.0;
  int refereeState = 0;
  bool removed = false, penalised = false, fallen = false;
};

struct ReplayRobot {
  double x = 0.0, y = 0.0, theta = 0.0;
  ReplayBelief belief;
};

struct ReplaySample {
  double t = 0.0;
  double matchTime = 0.0;             // s of play so far
  int redScore = -1, blueScore = -1;  // -1: the track has no score (older folders): from the goals
  double ballX = 0.0, ballY = 0.0;
  int refereeState = 0;
  std::vector<ReplayRobot> robots;
};

class ReplaySource final : public ViewSource {
 public:
  // Throws std::runtime_error naming the file (and line) that is missing or malformed.
  ReplaySource(const std::string& folder, const FieldModel& field);

  nlohmann::json info() override;
  nlohmann::json state() override;
  // From the robot's cycle log: the newest image logged in the last 2 s of the playhead.
  bool camera(int robot, std::string& out) override;
  ViewControls& controls() override { return controls_; }
  bool seek(double t) override;

  double duration() const { return samples_.empty() ? 0.0 : samples_.back().t; }
  const std::vector<ReplaySample>& samples() const { return samples_; }

 private:
  using Clock = std::chrono::steady_clock;
  void readTrack(const std::string& path);
  void readBeliefs(const std::string& path);
  void readSummary(const std::string& path);
  void readLogs(const std::string& folder);
  void countPlayingTime();  // only for a track without match_time_s
  double playhead();
  nlohmann::json robotJson(const ReplaySample& s, std::size_t i);

  nlohmann::json info_;
  std::vector<ReplaySample> samples_;
  std::vector<std::pair<bool, int>> robots_;    // red?, player
  std::vector<std::pair<double, bool>> goals_;  // match time, red scored
  bool trackHasClock_ = false;
  std::vector<std::unique_ptr<RobotLogReplay>> logs_;  // per robot, null: no log in the folder
  std::unique_ptr<firmware::RobotSnapshot> snapshot_;  // scratch for a robot's logged cycle
  std::unique_ptr<firmware::CameraShot> shot_;
  ViewControls controls_{1.0};
  std::mutex mutex_;
  double base_ = 0.0;  // s of recording at anchor_
  Clock::time_point anchor_ = Clock::now();
  bool wasPaused_ = false;
  double speed_ = 1.0;
};

}  // namespace trot::view
