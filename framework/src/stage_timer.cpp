#include "trot/framework/stage_timer.hpp"

#include <algorithm>

namespace trot {

void LatencyHistogram::add(hal::TimeNs ns) {
  ns = std::max<hal::TimeNs>(ns, 0);
  const hal::TimeNs us = ns / 1000;
  std::size_t bucket = 0;
  if (us < kFineBuckets) {
    bucket = static_cast<std::size_t>(us);
  } else {
    bucket = static_cast<std::size_t>(kFineBuckets + std::min<hal::TimeNs>((us - kFineBuckets) / 50, kCoarseBuckets - 1));
  }
  ++buckets_[bucket];
  ++count_;
  totalNs_ += ns;
  maxNs_ = std::max(maxNs_, ns);
}

double LatencyHistogram::percentileUs(double p) const {
  if (count_ == 0) return 0.0;
  const auto target = static_cast<std::uint64_t>(std::clamp(p, 0.0, 1.0) * static_cast<double>(count_ - 1)) + 1;
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < buckets_.size(); ++i) {
    seen += buckets_[i];
    if (seen >= target) {
      // Report the bucket's middle, capped by the largest value seen.
      const double us = i < kFineBuckets ? static_cast<double>(i) + 0.5
                                         : kFineBuckets + (static_cast<double>(i - kFineBuckets) + 0.5) * 50.0;
      return std::min(us, maxUs());
    }
  }
  return maxUs();
}

}  // namespace trot
