#pragma once
// Field coverage of a few robots (UChile's "good position" as a number): the mean distance from
// the points of a grid over the field to the nearest robot, lower is better; and the best place
// for one more robot by a grid search.
#include <vector>

#include "trot/evaluation/frame.hpp"

namespace trot::evaluation {

struct Point {
  double x = 0.0, y = 0.0;
};

class Coverage {
 public:
  // Grid points every gridMm over the field of play.
  explicit Coverage(Geometry geometry, double gridMm = 100.0);
  double cost(const std::vector<Point>& robots) const;
  // Where one robot more, with `fixed` standing, covers best: candidates every stepMm, insetMm
  // inside the lines. Returns the place and its cost.
  Point best(const std::vector<Point>& fixed, double stepMm, double insetMm, double& bestCost) const;
  const Geometry& geometry() const { return geometry_; }

 private:
  Geometry geometry_;
  std::vector<Point> grid_;
};

}  // namespace trot::evaluation
