#pragma once
// The receive skill's attempts in matches or drills (trap_attempts.csv, trap_decisions.csv of
// trot/evaluation/trap_attempts.hpp) as the learner's episodes: the decisions seen, each "ready"
// but the one that started the trap, clamped to the learner's range as receive.lua clamps them;
// reward +1 for a ball judged held, -1 for a trap that was not or for a ball that touched the
// robot before any trap (ch. 4.3). An attempt with neither trap nor touch had no reward: it is
// no episode.
#include <string>
#include <vector>

#include "trot/behaviors/trap_learner.hpp"
#include "trot/evaluation/trap_attempts.hpp"

namespace trot::tools::trap {

using Episode = std::vector<learning::TrapExperience>;

// With counterfactual traps, every decision before the attempt's trap (or of an attempt without
// one) also gives a one-step episode: a trap in that state, +1 when the simulator's hold would
// have had the ball (it came into the trap's reach between kCounterfactualEarlyS and
// TrapAttemptLog::kContactEndS after the decision), else -1. The states stay the robot's beliefs;
// only the outcome comes from the world's truth, as the rail's physics decides its outcomes.
inline constexpr double kCounterfactualEarlyS = 0.03;

// The episodes of one folder with trap_attempts.csv and trap_decisions.csv; throws naming
// file:line on a bad file.
std::vector<Episode> replayEpisodes(const std::string& folder, bool counterfactual = false);

}  // namespace trot::tools::trap
