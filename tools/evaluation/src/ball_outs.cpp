#include "trot/evaluation/ball_outs.hpp"

#include <algorithm>
#include <cmath>

namespace trot::evaluation {

const char* outLineName(OutLine line) {
  switch (line) {
    case OutLine::Side:
      return "side_line";
    case OutLine::OwnEnd:
      return "own_end_line";
    case OutLine::OpponentEnd:
      return "opponent_end_line";
  }
  return "side_line";
}

void BallOuts::add(const Frame& f) {
  if (f.ballOut && seen_ > 0) {
    // One more step at the last step's velocity: about where the ball crossed.
    double x = previous_[0], y = previous_[1];
    if (seen_ > 1) x += previous_[0] - beforePrevious_[0], y += previous_[1] - beforePrevious_[1];
    BallOut out;
    out.matchTime = f.matchTime;
    out.x = x;
    out.y = y;
    const bool overEnd = std::abs(x) - geometry_.halfLength > std::abs(y) - geometry_.halfWidth;
    if (f.lastTouch >= 0) {
      const RobotState& r = f.robot(f.lastTouch);
      out.team = r.team;
      out.player = r.player;
      if (overEnd) {
        const bool own = (x > 0.0) == (f.ownGoalSign[static_cast<std::size_t>(r.team)] > 0.0);
        out.line = own ? OutLine::OwnEnd : OutLine::OpponentEnd;
      }
    } else if (overEnd) {
      out.line = OutLine::OpponentEnd;  // nobody's: the line is named for red
    }
    outs_.push_back(out);
  }
  beforePrevious_ = previous_;
  previous_ = {f.ballX, f.ballY};
  // A ball put back has no velocity to extrapolate from.
  seen_ = f.ballOut || f.goal ? 1 : std::min(seen_ + 1, 2);
}

BallOutCounts BallOuts::counts(int team) const {
  BallOutCounts c;
  for (const auto& o : outs_) {
    if (o.team != team) continue;
    ++c.total;
    ++(o.line == OutLine::Side ? c.sideLine : o.line == OutLine::OwnEnd ? c.ownEndLine : c.opponentEndLine);
  }
  return c;
}

int BallOuts::byNobody() const {
  return static_cast<int>(std::count_if(outs_.begin(), outs_.end(), [](const BallOut& o) { return o.team < 0; }));
}

}  // namespace trot::evaluation
