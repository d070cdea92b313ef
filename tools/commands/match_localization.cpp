#include "match_localization.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

bool LocalizationTally::add(int robot, double timeS, double trueX, double trueY, double trueTheta, double estX,
                            double estY, double estTheta) {
  if (robot < 0 || robot >= static_cast<int>(tracks_.size())) return false;
  Track& t = tracks_[static_cast<std::size_t>(robot)];
  // The first sample of play counts as a placement too: the robots were just put down.
  if (!t.started || std::hypot(trueX - t.lastX, trueY - t.lastY) > kTeleportMm) t.settledAt = timeS + kSettleS;
  t.started = true;
  t.lastX = trueX;
  t.lastY = trueY;
  if (timeS < t.settledAt || !std::isfinite(estX) || !std::isfinite(estY) || !std::isfinite(estTheta)) return false;
  const double heading = std::remainder(estTheta - trueTheta, 2.0 * std::numbers::pi);
  t.positionMm.push_back(static_cast<float>(std::hypot(estX - trueX, estY - trueY)));
  t.headingDeg.push_back(static_cast<float>(std::abs(heading) * 180.0 / std::numbers::pi));
  return true;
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

void countBadPercepts(const FieldModel& field, double trueX, double trueY, double trueTheta,
                      const LandmarkPercepts& landmarks, const LinePointPercepts& linePoints, int& badLandmarks,
                      int& badLinePoints) {
  badLandmarks = 0;
  badLinePoints = 0;
  const double c = std::cos(trueTheta), s = std::sin(trueTheta);
  for (const Landmark& l : landmarks.landmarks) {
    Vec2 target;
    if (l.type == LandmarkType::Beacon && l.id < field.beacons.size()) {
      target = field.beacons[l.id].position;
    } else if (l.type != LandmarkType::Beacon && l.id < field.goals.size()) {
      const GoalModel& g = field.goals[l.id];
      target = l.type == LandmarkType::GoalCenter ? g.center() : l.type == LandmarkType::GoalPostLeft ? g.leftPost() : g.rightPost();
    } else {
      ++badLandmarks;
      continue;
    }
    const double dx = target.x - trueX, dy = target.y - trueY;
    const double bearing = std::remainder(std::atan2(dy, dx) - trueTheta - l.bearing, 2.0 * std::numbers::pi);
    const double distance = std::hypot(dx, dy);
    const bool distanceBad = l.distanceMm > 0.0F && std::abs(l.distanceMm - distance) > 0.4 * distance;
    if (std::abs(bearing) > 0.25 || distanceBad) ++badLandmarks;
  }
  const auto lines = field.lines();
  const double radius = field.centerCircleDiameter / 2.0;
  for (const Vec2& p : linePoints.points) {
    const double fx = trueX + c * p.x - s * p.y, fy = trueY + s * p.x + c * p.y;
    double best = std::abs(std::hypot(fx, fy) - radius);
    for (const auto& line : lines) {
      const double lx = line.to.x - line.from.x, ly = line.to.y - line.from.y;
      const double length2 = lx * lx + ly * ly;
      const double t = length2 > 0.0 ? std::clamp(((fx - line.from.x) * lx + (fy - line.from.y) * ly) / length2, 0.0, 1.0) : 0.0;
      best = std::min(best, std::hypot(fx - (line.from.x + t * lx), fy - (line.from.y + t * ly)));
    }
    if (best > 150.0) ++badLinePoints;
  }
}

LocalizationSeries::LocalizationSeries(const std::string& path) {
  if (path.empty()) return;
  out_.open(path);
  out_ << "robot,t_s,referee_state,true_x,true_y,true_theta,est_x,est_y,est_theta,error_mm,heading_error_deg,"
          "confidence,removed,penalised,fallen,firmware_state,landmarks,line_points,bad_landmarks,bad_line_points,odometry_x,odometry_y,"
          "odometry_theta,robot_contacts,counted\n";
}

void LocalizationSeries::add(int robot, const LocalizationRow& r) {
  if (!out_.is_open()) return;
  const double error = std::hypot(r.estX - r.trueX, r.estY - r.trueY);
  const double heading = std::abs(std::remainder(r.estTheta - r.trueTheta, 2.0 * std::numbers::pi)) * 180.0 / std::numbers::pi;
  char line[512];
  std::snprintf(line, sizeof line,
                "%d,%.2f,%d,%.0f,%.0f,%.3f,%.0f,%.0f,%.3f,%.0f,%.1f,%.3f,%d,%d,%d,%d,%d,%d,%d,%d,%.0f,%.0f,%.3f,%llu,%d\n", robot,
                r.timeS, r.refereeState, r.trueX, r.trueY, r.trueTheta, r.estX, r.estY, r.estTheta, error, heading,
                r.confidence, r.removed ? 1 : 0, r.penalised ? 1 : 0, r.fallen ? 1 : 0, r.firmwareState, r.landmarks,
                r.linePoints, r.badLandmarks, r.badLinePoints, r.odometryX, r.odometryY, r.odometryTheta, static_cast<unsigned long long>(r.robotContacts),
                r.counted ? 1 : 0);
  out_ << line;
}

}  // namespace trot::tools
