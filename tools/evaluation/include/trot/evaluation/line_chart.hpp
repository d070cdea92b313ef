#pragma once
// Line and scatter charts as PNG (OpenCV, beside bar_chart.hpp): learning curves with the spread
// over seeds as a shaded band, and points with one of three markers. Panels sit in a grid.
#include <array>
#include <string>
#include <vector>

namespace trot::evaluation {

struct Curve {
  std::string name;
  std::array<int, 3> bgr{200, 90, 40};
  std::vector<double> x, y;
  std::vector<double> low, high;  // the band, one per point, or empty
};

enum class Marker { Circle, Cross, Triangle };

struct Point {
  double x = 0.0, y = 0.0;
  Marker marker = Marker::Circle;
};

struct LinePanel {
  std::string title, xLabel, yLabel;
  double xMin = 0.0, xMax = 1.0, yMin = 0.0, yMax = 1.0;
  std::vector<Curve> curves;
  std::vector<Point> points;
  std::array<std::string, 3> markerNames{};  // legend for circle, cross, triangle (empty: none)
};

// Writes the panels `columns` to a row; throws std::runtime_error when the file cannot be written.
void writeLinePanels(const std::string& path, const std::vector<LinePanel>& panels, int columns = 1);

}  // namespace trot::evaluation
