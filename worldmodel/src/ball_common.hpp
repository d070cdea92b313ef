#pragma once
// Pieces shared by the ball trackers: the observed-velocity estimate and the report's score step.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "fast_math.hpp"
#include "trot/worldmodel/ball_tracker.hpp"

namespace trot::worldmodel::detail {

inline float length(Vec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }
inline bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// s := max(s - maxdown, min(s + maxup, exp(-tau * distance))): the report's bounded score step.
inline float stepScore(float s, float distance, float tau, float maxUp, float maxDown) {
  const float score = fastNegExp(tau * distance);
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
  // breakDistance > 0: when two observations in a row miss the line fitted to the ones before by
  // more than this (mm), the ball has changed its motion (a rebound, a kick): the fit restarts
  // from the last three observations, and breaks() counts it.
  VelocityObserver(int window, int maxGap, int minObservations, float breakDistance = 0.0F)
      : window_(std::clamp(window, 2, kCapacity)),
        maxGap_(std::max(1, maxGap)),
        minObservations_(std::clamp(minObservations, 2, window_)),
        breakDistance_(breakDistance) {}
  void reset() {
    count_ = 0;
    misses_ = 0;
  }
  // True when the last add() detected a change of motion.
  bool broke() const { return broke_; }
  void transform(const Pose2& motion) {
    for (int i = 0; i < count_; ++i) points_[index(i)] = toNewFrame(points_[index(i)], motion);
  }
  // Adds this frame's observation and returns whether v_o is known.
  bool add(std::int64_t frame, Vec2 p, Vec2& velocity) {
    broke_ = false;
    while (count_ > 0 && frame - frames_[index(0)] > maxGap_) drop();
    if (breakDistance_ > 0.0F && count_ >= 3) {
      Vec2 v;
      Vec2 at;
      float spread = 1.0F;
      if (fit(v, at, frame, &spread)) {
        const auto ahead = static_cast<float>(frame - frames_[index(count_ - 1)]);
        const float miss = length({p.x - (at.x + v.x * ahead), p.y - (at.y + v.y * ahead)});
        // The threshold grows with the uncertainty of the extrapolation of a short fit.
        misses_ = miss > breakDistance_ * spread ? misses_ + 1 : 0;
        // Two misses in a row: keep the point before the first miss (often the rebound point
        // itself) and that miss, and fit from them and this observation on.
        if (misses_ >= 2) {
          while (count_ > 2) drop();
          misses_ = 0;
          broke_ = true;
        }
      }
    }
    if (count_ == window_) drop();
    frames_[(start_ + count_) % kCapacity] = frame;
    points_[(start_ + count_) % kCapacity] = p;
    ++count_;
    if (count_ < minObservations_) return false;
    Vec2 at;
    return fit(velocity, at, frame, nullptr);
  }

 private:
  // Least-squares line through the window: its slope and its value at the newest frame. With
  // `spread`, also sqrt(1 + 1/n + (at - mean t)^2 / Stt): how much more a point extrapolated to
  // frame `at` scatters about the line than a single observation does.
  bool fit(Vec2& velocity, Vec2& atNewest, std::int64_t at, float* spread) const {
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
    const double vx = (n * stx - st * sx) / denominator;
    const double vy = (n * sty - st * sy) / denominator;
    const double tn = static_cast<double>(frames_[index(count_ - 1)]) - t0;
    if (spread != nullptr) {
      const double mt = st / n;
      const double ta = static_cast<double>(at) - t0 - mt;
      *spread = static_cast<float>(std::sqrt(1.0 + 1.0 / n + ta * ta / (stt - n * mt * mt)));
    }
    velocity = {static_cast<float>(vx), static_cast<float>(vy)};
    atNewest = {static_cast<float>((sx - vx * st) / n + vx * tn), static_cast<float>((sy - vy * st) / n + vy * tn)};
    return finite(velocity) && finite(atNewest);
  }

  int index(int i) const { return (start_ + i) % kCapacity; }
  void drop() {
    start_ = (start_ + 1) % kCapacity;
    --count_;
  }
  int window_;
  int maxGap_;
  int minObservations_;
  float breakDistance_;
  int misses_ = 0;
  bool broke_ = false;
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
