#pragma once
// Hardware in the loop: the robots of a match that are firmware processes over the bridge,
// admitted before the first step and taken out of the match when they leave it.
#include <string>
#include <vector>

#include "match_options.hpp"
#include "match_setup.hpp"
#include "trot/hal/bridge_server.hpp"

namespace trot::tools {

// Opens the hub and the bridge and waits for --external firmware processes; marks their slots
// in match.external. False with `error` when any of that fails.
bool connectExternal(Match& match, const MatchOptions& o, std::string& error);

// The robots that left during this step leave the referee's and the network's match too (once
// each); the match goes on without them. Empties `departures`.
void removeDeparted(Match& match, std::vector<hal::bridge::Departure>& departures, double simTime);

}  // namespace trot::tools
