#pragma once
// Hand-made tracks for the metric tests: a builder that lays down steps of 10 ms with the ball
// and the robots where a test puts them. Red defends +x and blue -x unless a test swaps them.
#include <vector>

#include "trot/evaluation/frame.hpp"

namespace trot::evaluation::testing {

inline constexpr double kDt = 0.01;

class Track {
 public:
  // Robots 0..n-1: the first `red` are red players 1.., the rest blue players 1...
  explicit Track(int red = 2, int blue = 2) {
    frame_.playing = true;
    frame_.robotCount = red + blue;
    for (int i = 0; i < red + blue; ++i) {
      RobotState& r = frame_.robots[static_cast<std::size_t>(i)];
      r.team = i < red ? 0 : 1;
      r.player = i < red ? i + 1 : i - red + 1;
      r.x = 0.0, r.y = 3000.0;  // off to the side, out of the way, until a test moves them
    }
  }
  Frame& next() {
    frame_.t += kDt;
    frame_.dt = kDt;
    if (frame_.playing) frame_.matchTime += kDt;
    frame_.kicked = 0;
    frame_.ballOut = frame_.goal = false;
    return frame_;
  }
  void robot(int i, double x, double y) {
    frame_.robots[static_cast<std::size_t>(i)].x = x;
    frame_.robots[static_cast<std::size_t>(i)].y = y;
  }
  // Steps while the ball stands at (x, y).
  void hold(double x, double y, double seconds) {
    for (int n = steps(seconds); n > 0; --n) {
      Frame& f = next();
      f.ballX = x, f.ballY = y;
      frames_.push_back(f);
    }
  }
  // Robot `robot` kicks the ball from where it lies: it then rolls at (vx, vy) mm/s.
  void kick(int robot, double vx, double vy, double seconds) {
    const double x0 = frame_.ballX, y0 = frame_.ballY;
    for (int n = 1; n <= steps(seconds); ++n) {
      Frame& f = next();
      if (n == 1) f.kicked = 1U << robot, f.lastTouch = robot;
      f.ballX = x0 + vx * kDt * n, f.ballY = y0 + vy * kDt * n;
      frames_.push_back(f);
    }
  }
  void touch(int robot) { frame_.lastTouch = robot; }
  Frame& frame() { return frame_; }
  const std::vector<Frame>& frames() const { return frames_; }
  void push(const Frame& f) { frames_.push_back(f); }

  static int steps(double seconds) { return static_cast<int>(seconds / kDt + 0.5); }

 private:
  Frame frame_;
  std::vector<Frame> frames_;
};

template <class Metric>
void feed(Metric& metric, const Track& track) {
  for (const Frame& f : track.frames()) metric.add(f);
}

}  // namespace trot::evaluation::testing
