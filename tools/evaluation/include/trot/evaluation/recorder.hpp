#pragma once
// Watches a match step by step: after every world and referee step it turns what it sees into
// a Frame for the metrics, and at the end adds the referee's records. It only reads the World and
// the Referee, so a match plays the same with or without it.
//
//   MatchRecorder recorder(world, referee);
//   while (...) { world.step(dt); referee.step(dt); recorder.step(world, referee, dt); }
//   summary["metrics"] = recorder.finish(referee);
#include <array>
#include <nlohmann/json.hpp>

#include "trot/evaluation/match_metrics.hpp"
#include "trot/sim/referee.hpp"
#include "trot/sim/world.hpp"

namespace trot::evaluation {

class MatchRecorder {
 public:
  // ballDampingPerS: the World's ball damping (WorldOptions::ballDamping).
  MatchRecorder(const sim::World& world, const sim::Referee& referee, double ballDampingPerS,
                MetricOptions options = {});
  void step(const sim::World& world, const sim::Referee& referee, double dt);
  nlohmann::json finish(const sim::Referee& referee);
  const MatchMetrics& metrics() const { return metrics_; }

 private:
  MatchMetrics metrics_;
  Frame frame_;
  std::array<int, kMaxRobots> kicks_{};
  int ballOuts_ = 0;
  std::size_t goals_ = 0;
};

// The referee's goals and penalties, and the team messages when it counts them.
RefereeFacts refereeFacts(const sim::Referee& referee);

}  // namespace trot::evaluation
