#pragma once
// What a `trot match` says about itself when it is over: summary.json (the result, per robot and
// per team; the same for the same seed but for the real-time factor) and timing.json (where the
// wall-clock time went).
#include <nlohmann/json.hpp>

#include "match_loop.hpp"
#include "match_options.hpp"
#include "match_setup.hpp"

namespace trot::tools {

nlohmann::json summaryJson(const Match& match, const MatchLoop& loop, const MatchOptions& o);
nlohmann::json timingJson(const Match& match, const MatchLoop& loop);

}  // namespace trot::tools
