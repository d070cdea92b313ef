#pragma once
// Pieces shared by the ball trackers: the observed-velocity estimate and the report's score step.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "trot/firmware/worldmodel/ball_tracker.hpp"

namespace trot::worldmodel::detail {

inline float length(Vec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }
inline bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// s := max(s - maxdown, min(s + maxup, exp(-tau * distance))): the report's bounded score step.
inline float stepScore(float s, float distance, float tau, float maxUp, float maxDown) {
  const float score = std::exp(-tau * distance);
  return std::max(s - maxDown, std::min(s + maxUp, score));
}

// Rotates and shifts a point by a rigid motion of the frame (x, y, theta of the new frame in the
// old one), i.e. expresses an old-frame point in the new frame.
inline Vec2 toNewFrame(Vec2 p, const Pose2& motion) {
  const float c = std::cos(motion.theta);
  const float s = std::sin(motion.theta);
  const float dx = p.x - motion.x;
  const float dy = p.y - motion.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}
inline Vec2 rotateToNewFrame(Vec2 v, const Pose2& motion) {
  const float c = std::cos(motion.theta);
  const float s = std::sin(motion.theta);
  return {c * v.x + s * v.y, -s * v.x + c * v.y};
}

// The "observed velocity" v_o. The report takes (p_o - p_last) / dt; with a window of 2 this is
// exactly that. A longer window fits a least-squares line through the last observations, which
// divides the noise of the difference of two noisy positions by roughly sqrt(window^3 / 12).
class VelocityObserver {
 public:
  static constexpr int kCapacity = 16;
  VelocityObserver(int window, int maxGap, int minObservations)
      : window_(std::clamp(window, 2, kCapacity)), maxGap_(std::max(1, maxGap)), minObservations_(std::clamp(minObservations, 2, window_)) {}
  void reset() { count_ = 0; }
  void transform(const Pose2& motion) {
    for (int i = 0; i < count_; ++i) points_[index(i)] = toNewFrame(points_[index(i)], motion);
  }
  // Adds this frame's observation and returns whether v_o is known.
  bool add(std::int64_t frame, Vec2 p, Vec2& velocity) {
    while (count_ > 0 && frame - frames_[index(0)] > maxGap_) drop();
    if (count_ == window_) drop();
    frames_[(start_ + count_) % kCapacity] = frame;
    points_[(start_ + count_) % kCapacity] = p;
    ++count_;
    if (count_ < minObservations_) return false;
    double st = 0, sx = 0, sy = 0, stt = 0, stx = 0, sty = 0;
    const double t0 = static_cast<double>(frames_[index(0)]);
    for (int i = 0; i < count_; ++i) {
      const double t = static_cast<double>(frames_[index(i)]) - t0;
      st += t;
      stt += t * t;
      const double x = points_[index(i)].x;
      const double y = points_[index(i)].y;
      sx += x;
      sy += y;
      stx += t * x;
      sty += t * y;
    }
    const double n = count_;
    const double denominator = n * stt - st * st;
    if (denominator <= 0.0) return false;
    velocity = {static_cast<float>((n * stx - st * sx) / denominator), static_cast<float>((n * sty - st * sy) / denominator)};
    return finite(velocity);
  }

 private:
  int index(int i) const { return (start_ + i) % kCapacity; }
  void drop() {
    start_ = (start_ + 1) % kCapacity;
    --count_;
  }
  int window_;
  int maxGap_;
  int minObservations_;
  std::array<std::int64_t, kCapacity> frames_{};
  std::array<Vec2, kCapacity> points_{};
  int start_ = 0;
  int count_ = 0;
};

// Frames since the last update: at least 1, at most maxGap (a long gap is not extrapolated).
inline int framesSince(std::int64_t& last, bool& started, std::int64_t frame, int maxGap) {
  const std::int64_t d = started ? frame - last : 1;
  started = true;
  last = frame;
  return static_cast<int>(std::clamp<std::int64_t>(d, 1, std::max(1, maxGap)));
}

}  // namespace trot::worldmodel::detail
