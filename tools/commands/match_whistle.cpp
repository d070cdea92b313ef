#include "match_whistle.hpp"

#include <algorithm>
#include <cmath>

namespace trot::tools {
namespace {
constexpr double kMovedMm = 30.0;
constexpr double kWatchS = 15.0;

double median(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}
}  // namespace

void WhistleReaction::observe(const sim::World& world, const sim::Referee& referee) {
  const auto& whistles = referee.whistles();
  while (kickoffs_.size() < whistles.size()) {
    Kickoff k;
    k.whistle = whistles[kickoffs_.size()];
    for (int i = 0; i < world.robotCount(); ++i) {
      const sim::SimRobot& r = world.robot(i);
      k.startX.push_back(r.x);
      k.startY.push_back(r.y);
      k.started.push_back(r.removed ? -2.0 : -1.0);  // -2: off the field, not counted
    }
    kickoffs_.push_back(std::move(k));
  }
  if (kickoffs_.empty()) return;
  Kickoff& k = kickoffs_.back();
  const double since = world.time() - k.whistle;
  if (since > kWatchS) return;
  for (int i = 0; i < world.robotCount(); ++i) {
    auto& started = k.started[static_cast<std::size_t>(i)];
    const sim::SimRobot& r = world.robot(i);
    if (started != -1.0 || r.removed) continue;
    if (std::hypot(r.x - k.startX[static_cast<std::size_t>(i)], r.y - k.startY[static_cast<std::size_t>(i)]) > kMovedMm)
      started = since;
  }
}

nlohmann::json WhistleReaction::summary() const {
  nlohmann::json list = nlohmann::json::array();
  std::vector<double> firsts;
  std::vector<double> all;
  int standing = 0;
  for (const Kickoff& k : kickoffs_) {
    double first = -1.0;
    for (double s : k.started) {
      if (s >= 0.0) {
        all.push_back(s);
        first = first < 0.0 ? s : std::min(first, s);
      } else if (s == -1.0) {
        ++standing;
      }
    }
    if (first >= 0.0) firsts.push_back(first);
    list.push_back({{"whistle_s", k.whistle}, {"first_step_s", first}});
  }
  return {{"kickoff_whistles", kickoffs_.size()},
          {"median_first_step_s", median(firsts)},
          {"median_robot_start_s", median(all)},
          {"robots_still_standing_after_15_s", standing},
          {"kickoffs", list}};
}

}  // namespace trot::tools
