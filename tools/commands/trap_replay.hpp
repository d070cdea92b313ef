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

namespace trot::tools::trap {

using Episode = std::vector<learning::TrapExperience>;

// The episodes of one folder with trap_attempts.csv and trap_decisions.csv; throws naming
// file:line on a bad file.
std::vector<Episode> replayEpisodes(const std::string& folder);

}  // namespace trot::tools::trap
