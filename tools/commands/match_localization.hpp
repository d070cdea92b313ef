#pragma once
// How well each in-process robot of `trot match` knows where it is during play: its firmware's
// RobotPose against the world's truth, sampled every 100 ms while the game is playing, leaving
// out the 5 s after the robot was moved by hand (manual placement, a penalty's removal and
// return: a kidnap the filter must first recover from, measured apart by `trot experiment
// localization`).
#include <nlohmann/json.hpp>
#include <vector>

namespace trot::tools {

class LocalizationTally {
 public:
  LocalizationTally(int robots, double expectedSamplesPerRobot);
  void add(int robot, double timeS, double trueX, double trueY, double trueTheta, double estX, double estY,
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

}  // namespace trot::tools
