#include "trot/evaluation/coverage.hpp"

#include <cmath>
#include <limits>

namespace trot::evaluation {

Coverage::Coverage(Geometry geometry, double gridMm) : geometry_(geometry) {
  for (double x = -geometry.halfLength; x <= geometry.halfLength + 1e-9; x += gridMm)
    for (double y = -geometry.halfWidth; y <= geometry.halfWidth + 1e-9; y += gridMm) grid_.push_back({x, y});
}

double Coverage::cost(const std::vector<Point>& robots) const {
  if (robots.empty() || grid_.empty()) return 0.0;
  double sum = 0.0;
  for (const Point& g : grid_) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Point& r : robots) nearest = std::min(nearest, std::hypot(g.x - r.x, g.y - r.y));
    sum += nearest;
  }
  return sum / static_cast<double>(grid_.size());
}

Point Coverage::best(const std::vector<Point>& fixed, double stepMm, double insetMm, double& bestCost) const {
  std::vector<Point> robots = fixed;
  robots.push_back({});
  Point best;
  bestCost = std::numeric_limits<double>::infinity();
  for (double x = -geometry_.halfLength + insetMm; x <= geometry_.halfLength - insetMm + 1e-9; x += stepMm)
    for (double y = -geometry_.halfWidth + insetMm; y <= geometry_.halfWidth - insetMm + 1e-9; y += stepMm) {
      robots.back() = {x, y};
      const double c = cost(robots);
      if (c < bestCost) bestCost = c, best = {x, y};
    }
  return best;
}

}  // namespace trot::evaluation
