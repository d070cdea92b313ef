#pragma once
// Ball-outs by who put the ball out (the robot that touched it last) and where: over a side
// line, or over the end line of the putting team's own goal or its opponent's. The referee puts
// the ball back in the step it goes out, so where it crossed is extrapolated from the two steps
// before.
#include <array>
#include <vector>

#include "trot/evaluation/frame.hpp"

namespace trot::evaluation {

enum class OutLine { Side, OwnEnd, OpponentEnd };
const char* outLineName(OutLine line);

struct BallOut {
  double matchTime = 0.0;
  int team = -1;  // -1: nobody had touched the ball
  int player = 0;
  double x = 0.0, y = 0.0;  // where it went out, field frame
  OutLine line = OutLine::Side;
};

struct BallOutCounts {
  int total = 0;
  int sideLine = 0;
  int ownEndLine = 0;
  int opponentEndLine = 0;
};

class BallOuts {
 public:
  explicit BallOuts(Geometry geometry) : geometry_(geometry) { outs_.reserve(128); }
  void add(const Frame& frame);
  const std::vector<BallOut>& outs() const { return outs_; }
  BallOutCounts counts(int team) const;
  int byNobody() const;

 private:
  Geometry geometry_;
  std::vector<BallOut> outs_;
  int seen_ = 0;  // previous positions known
  std::array<double, 2> previous_{}, beforePrevious_{};
};

}  // namespace trot::evaluation
