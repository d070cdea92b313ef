#pragma once
// What the metrics read of the referee beyond its records, each in one place: the side a team
// defends and the team messages it counted.
#include <cstdint>
#include <optional>

#include "trot/sim/referee.hpp"

namespace trot::evaluation {

// +1: `team` defends the +x goal now, -1: the -x goal.
double ownGoalSign(const sim::Referee& referee, sim::Uniform team);

// The team messages `team` has sent, when the referee counts them.
std::optional<std::uint64_t> teamMessages(const sim::Referee& referee, sim::Uniform team);

}  // namespace trot::evaluation
