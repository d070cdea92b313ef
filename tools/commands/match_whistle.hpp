#pragma once
// How fast the robots start after the referee's whistle: for each kick-off whistle, when each
// robot on the field first moved (its body 30 mm from where it stood at the whistle), within the
// 15 s before the GameController would have said Playing.
#include <vector>

#include <nlohmann/json.hpp>

#include "trot/sim/referee.hpp"
#include "trot/sim/world.hpp"

namespace trot::tools {

class WhistleReaction {
 public:
  // Call once per physics step, after the referee stepped.
  void observe(const sim::World& world, const sim::Referee& referee);
  // Per whistle the first robot's start and each robot's (s after the whistle; -1: did not start).
  nlohmann::json summary() const;

 private:
  struct Kickoff {
    double whistle = 0.0;
    std::vector<double> startX, startY;
    std::vector<double> started;  // s after the whistle, -1 while standing
  };
  std::vector<Kickoff> kickoffs_;
};

}  // namespace trot::tools
