#pragma once
// The pictures of a `trot match`: the track of the ball and the robots (track.csv, field.png) and
// the ball's heat map (heatmap.png). summary.json and timing.json are match_summary.hpp's.
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "trot/framework/field_model.hpp"
#include "trot/sim/referee.hpp"

namespace trot::tools {

struct TrackSample {
  double t = 0.0;
  double ballX = 0.0, ballY = 0.0;
  std::array<std::array<double, 3>, sim::kMaxSceneRobots> robots{};
  double matchTime = 0.0;  // s of play (the referee's clock)
  int redScore = 0, blueScore = 0;
};

struct MatchTrack {
  std::vector<TrackSample> samples;
  std::vector<int> heat;  // ball time per 100 mm cell over the carpet
  int cellsX = 0, cellsY = 0;
  void init(const FieldModel& field);
  void addHeat(const FieldModel& field, double x, double y);
};

// `title`: the teams, score, seed and length (the pictures' first line).
void writeFieldPng(const std::string& path, const FieldModel& field, const MatchTrack& track, const sim::World& world,
                   const std::string& title);
// `stepS`: the time one heat count stands for (a motion step).
void writeHeatmapPng(const std::string& path, const FieldModel& field, const MatchTrack& track,
                     const std::string& title, double stepS);
void writeTrackCsv(const std::string& path, const MatchTrack& track, int robots);

}  // namespace trot::tools
