// Field coverage: one robot in the centre covers better than one in a corner, and the grid search
// puts a third robot where two standing ones leave the most field uncovered.
#include "trot/evaluation/coverage.hpp"

#include <gtest/gtest.h>

namespace trot::evaluation {
namespace {

TEST(Coverage, TheCentreCoversBetterThanACorner) {
  const Coverage c(Geometry{}, 100.0);
  EXPECT_LT(c.cost({{0, 0}}), c.cost({{2700, 1800}}));
  // A small field by hand: 2 x 2 m, grid every 1 m (9 points), one robot in the centre.
  Geometry g;
  g.halfLength = 1000, g.halfWidth = 1000;
  const Coverage small(g, 1000.0);
  const double expected = (4 * 1000.0 + 4 * std::sqrt(2.0) * 1000.0) / 9.0;
  EXPECT_NEAR(small.cost({{0, 0}}), expected, 1e-6);
}

TEST(Coverage, TheBestThirdRobotGoesWhereTheOthersAreNot) {
  const Coverage c(Geometry{}, 100.0);
  double cost = 0.0;
  // Two robots in the left half: the best third place is in the right half.
  const Point p = c.best({{-1350, 900}, {-1350, -900}}, 300.0, 150.0, cost);
  EXPECT_GT(p.x, 500.0);
  EXPECT_NEAR(p.y, 0.0, 450.0);
  EXPECT_LT(cost, c.cost({{-1350, 900}, {-1350, -900}, {-1350, 0}}));
}

}  // namespace
}  // namespace trot::evaluation
