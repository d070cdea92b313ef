#pragma once
// Bar charts as PNG (OpenCV, as the match's field.png): the series' ball-position histograms and
// goals per match, the experiments' figures. Several panels stack in one picture.
#include <array>
#include <string>
#include <vector>

namespace trot::evaluation {

struct BarSeries {
  std::string name;
  std::array<int, 3> bgr{60, 60, 200};
  std::vector<double> values;
  std::vector<double> errors;  // one per value (drawn as whiskers), or empty
};

struct BarChart {
  std::string title;
  std::vector<std::string> labels;  // one per group of bars
  std::vector<BarSeries> series;    // each has one value per label
  double yMax = 0.0;                // 0: from the data
};

// Writes the panels one below the other; throws std::runtime_error when the file cannot be written.
void writeBarCharts(const std::string& path, const std::vector<BarChart>& panels);

}  // namespace trot::evaluation
