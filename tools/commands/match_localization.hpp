#pragma once
// How well each in-process robot of `trot match` knows where it is during play: its firmware's
// RobotPose against the world's truth, sampled every 100 ms while the game is playing, leaving
// out the 5 s after the robot was moved by hand (manual placement, a penalty's removal and
// return: a kidnap the filter must first recover from, measured apart by `trot experiment
// localization`).
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "trot/framework/field_model.hpp"
#include "trot/representations/percepts.hpp"

namespace trot::tools {

class LocalizationTally {
 public:
  LocalizationTally(int robots, double expectedSamplesPerRobot);
  // True when the sample was counted (not within kSettleS of a placement, finite estimate).
  bool add(int robot, double timeS, double trueX, double trueY, double trueTheta, double estX, double estY,
           double estTheta);
  // {samples, mean_mm, median_mm, p95_mm, heading_mean_deg}; for one robot, or pooled.
  nlohmann::json robotJson(int robot) const;
  nlohmann::json pooledJson(const std::vector<int>& robots) const;

  static constexpr double kTeleportMm = 150.0;  // a jump between samples no walk or push makes
  static constexpr double kSettleS = 5.0;

 private:
  struct Track {
    std::vector<float> positionMm;
    std::vector<float> headingDeg;
    double lastX = 0.0;
    double lastY = 0.0;
    double settledAt = 0.0;
    bool started = false;
  };
  static nlohmann::json summarise(std::vector<float> position, const std::vector<float>& heading);
  std::vector<Track> tracks_;
};

// One row of the per-robot time series (localization.csv next to summary.json): what the
// robot believes, the truth, and what happened to it, every 100 ms in every game state.
struct LocalizationRow {
  double timeS = 0.0;     // simulated time since the start
  int refereeState = 0;   // protocol::gc::State of the referee
  double trueX = 0.0, trueY = 0.0, trueTheta = 0.0;
  double estX = 0.0, estY = 0.0, estTheta = 0.0;
  double confidence = 0.0;
  bool removed = false;    // the world has the robot off the field (penalised)
  bool penalised = false;  // the firmware's GameState says so
  bool fallen = false;
  int firmwareState = 0;   // the firmware's GamePhaseState
  int landmarks = 0;       // this cognition frame's landmark percepts
  int linePoints = 0;      // and line points
  int badLandmarks = 0;    // landmarks that do not fit the true pose (bearing > 0.25 rad or distance > 40 % off)
  int badLinePoints = 0;   // line points more than 150 mm from every line, seen from the true pose
  double odometryX = 0.0, odometryY = 0.0, odometryTheta = 0.0;  // MotionInfo.odometry (accumulated)
  std::uint64_t robotContacts = 0;  // physics steps touching another robot, since the start
  bool counted = false;             // counted by LocalizationTally
};

// Counts this frame's percepts that the truth contradicts (false or misidentified landmarks,
// line points on something that is not a line, e.g. a white robot body).
void countBadPercepts(const FieldModel& field, double trueX, double trueY, double trueTheta,
                      const LandmarkPercepts& landmarks, const LinePointPercepts& linePoints, int& badLandmarks,
                      int& badLinePoints);

class LocalizationSeries {
 public:
  // Writes the header; an empty path writes nothing.
  explicit LocalizationSeries(const std::string& path);
  void add(int robot, const LocalizationRow& row);

 private:
  std::ofstream out_;
};

}  // namespace trot::tools
