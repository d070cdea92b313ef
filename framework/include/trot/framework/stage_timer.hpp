#pragma once
// Per-stage timing against a budget, as ArduPilot's scheduler counts overruns. An overrun is a
// stage that ran longer than its budget; a slip is a stage that started later than its place in
// the cycle's budget (the cycle started late, or earlier stages overran). Samples are kept in a
// fixed histogram so percentiles cost no allocation.
#include <array>
#include <cstdint>
#include <string>

#include "trot/hal/types.hpp"

namespace trot {

class LatencyHistogram {
 public:
  // 1 µs buckets up to 2 ms, then 50 µs buckets up to 100 ms; larger values land in the last.
  void add(hal::TimeNs ns);
  double percentileUs(double p) const;
  std::uint64_t count() const { return count_; }
  double maxUs() const { return static_cast<double>(maxNs_) / 1000.0; }
  double meanUs() const { return count_ == 0 ? 0.0 : static_cast<double>(totalNs_) / 1000.0 / static_cast<double>(count_); }

 private:
  static constexpr int kFineBuckets = 2000;
  static constexpr int kCoarseBuckets = 1960;
  std::array<std::uint32_t, kFineBuckets + kCoarseBuckets> buckets_{};
  std::uint64_t count_ = 0;
  hal::TimeNs maxNs_ = 0;
  hal::TimeNs totalNs_ = 0;
};

struct StageStats {
  std::string name;
  hal::TimeNs budget = 0;
  hal::TimeNs plannedOffset = 0;  // where the stage should start within its cycle
  std::uint64_t runs = 0;
  std::uint64_t overruns = 0;
  std::uint64_t slips = 0;
  LatencyHistogram duration;
};

struct LoopStats {
  std::string name;
  hal::TimeNs period = 0;       // the loop's budget for one whole cycle
  std::uint64_t cycles = 0;
  std::uint64_t slips = 0;      // cycles that started later than their frame plus slack
  std::uint64_t overruns = 0;   // cycles whose stages together ran past the period
  std::uint64_t missedFrames = 0;
  LatencyHistogram cycleTime;
};

}  // namespace trot
