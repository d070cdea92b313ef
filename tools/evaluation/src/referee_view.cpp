#include "trot/evaluation/referee_view.hpp"

namespace trot::evaluation {

double ownGoalSign(const sim::Referee& referee, sim::Uniform team) { return referee.ownGoalSign(team); }

std::optional<std::uint64_t> teamMessages(const sim::Referee& referee, sim::Uniform team) {
  return referee.teamMessages(team);
}

}  // namespace trot::evaluation
