#include "match_localization.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace trot::tools {

LocalizationTally::LocalizationTally(int robots, double expectedSamplesPerRobot)
    : tracks_(static_cast<std::size_t>(std::max(0, robots))) {
  for (auto& t : tracks_) {
    t.positionMm.reserve(static_cast<std::size_t>(expectedSamplesPerRobot));
    t.headingDeg.reserve(static_cast<std::size_t>(expectedSamplesPerRobot));
  }
}

void LocalizationTally::add(int robot, double timeS, double trueX, double trueY, double trueTheta, double estX,
                            double estY, double estTheta) {
  if (robot < 0 || robot >= static_cast<int>(tracks_.size())) return;
  Track& t = tracks_[static_cast<std::size_t>(robot)];
  // The first sample of play counts as a placement too: the robots were just put down.
  if (!t.started || std::hypot(trueX - t.lastX, trueY - t.lastY) > kTeleportMm) t.settledAt = timeS + kSettleS;
  t.started = true;
  t.lastX = trueX;
  t.lastY = trueY;
  if (timeS < t.settledAt || !std::isfinite(estX) || !std::isfinite(estY) || !std::isfinite(estTheta)) return;
  const double heading = std::remainder(estTheta - trueTheta, 2.0 * std::numbers::pi);
  t.positionMm.push_back(static_cast<float>(std::hypot(estX - trueX, estY - trueY)));
  t.headingDeg.push_back(static_cast<float>(std::abs(heading) * 180.0 / std::numbers::pi));
}

nlohmann::json LocalizationTally::summarise(std::vector<float> position, const std::vector<float>& heading) {
  if (position.empty()) return {{"samples", 0}};
  const auto n = position.size();
  const double mean = std::accumulate(position.begin(), position.end(), 0.0) / static_cast<double>(n);
  const double headingMean = std::accumulate(heading.begin(), heading.end(), 0.0) / static_cast<double>(n);
  auto at = [&](double q) {
    const auto k = std::min(n - 1, static_cast<std::size_t>(q * static_cast<double>(n)));
    std::nth_element(position.begin(), position.begin() + static_cast<long>(k), position.end());
    return static_cast<double>(position[k]);
  };
  const double median = at(0.5);
  const double p95 = at(0.95);
  auto round1 = [](double v) { return std::round(v * 10.0) / 10.0; };
  return {{"samples", n},
          {"mean_mm", round1(mean)},
          {"median_mm", round1(median)},
          {"p95_mm", round1(p95)},
          {"heading_mean_deg", round1(headingMean)}};
}

nlohmann::json LocalizationTally::robotJson(int robot) const {
  if (robot < 0 || robot >= static_cast<int>(tracks_.size())) return {{"samples", 0}};
  const Track& t = tracks_[static_cast<std::size_t>(robot)];
  return summarise(t.positionMm, t.headingDeg);
}

nlohmann::json LocalizationTally::pooledJson(const std::vector<int>& robots) const {
  std::vector<float> position, heading;
  for (int r : robots) {
    if (r < 0 || r >= static_cast<int>(tracks_.size())) continue;
    const Track& t = tracks_[static_cast<std::size_t>(r)];
    position.insert(position.end(), t.positionMm.begin(), t.positionMm.end());
    heading.insert(heading.end(), t.headingDeg.begin(), t.headingDeg.end());
  }
  return summarise(std::move(position), heading);
}

}  // namespace trot::tools
