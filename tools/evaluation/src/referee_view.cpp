#include "trot/evaluation/referee_view.hpp"

namespace trot::evaluation {

double ownGoalSign(const sim::Referee&, sim::Uniform team) {
  // The league's rule as the referee applies it: red defends +x, blue -x, for the whole match.
  return protocol::gc::ownGoalSign(team == sim::Uniform::Red ? protocol::gc::kColourRed : protocol::gc::kColourBlue);
}

std::optional<std::uint64_t> teamMessages(const sim::Referee&, sim::Uniform) {
  return std::nullopt;  // this referee does not count them
}

}  // namespace trot::evaluation
