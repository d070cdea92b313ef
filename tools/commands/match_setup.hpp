#pragma once
// The pieces of a `trot match` before the first step: each team's config, the failures to
// inject, the world with its referee, network and bridge, and the robots on it.
#include <memory>
#include <string>
#include <vector>

#include "match_failures.hpp"
#include "match_network.hpp"
#include "match_options.hpp"
#include "trot/firmware/runtime.hpp"
#include "trot/framework/config.hpp"
#include "trot/framework/field_model.hpp"
#include "trot/hal/bridge_server.hpp"
#include "trot/sim/referee.hpp"
#include "trot/sim/sim_backend.hpp"
#include "trot/sim/world.hpp"

namespace trot::tools {

// The config every robot starts from, each team's copy with its behaviour engine
// (--red-strategy / --blue-strategy), and a stationary goalkeeper's (the built-in behaviour that
// stands and scans).
struct MatchConfigs {
  Config base;
  Config red;
  Config blue;
  Config stationaryKeeper;
};
MatchConfigs matchConfigs(const ConfigSchema& schema, const MatchOptions& o);

// --failure and --gc-silence-after as failure specs; throws std::invalid_argument on a bad one.
std::vector<FailureSpec> matchFailures(const MatchOptions& o);

struct Player {
  std::unique_ptr<sim::SimBackend> backend;
  std::unique_ptr<firmware::Runtime> runtime;  // null: a firmware process over the bridge
  std::string removedReason;                   // set when an external robot left the match
  double removedAt = -1.0;
};

// Everything shared by the robots of a match. The robots come last, so they go before the
// bridge, the network and the world they use.
struct Match {
  Match(const FieldModel& field, const Config& config, const MatchOptions& o);
  Match(const Match&) = delete;
  Match& operator=(const Match&) = delete;

  const FieldModel& field;
  sim::World world;
  sim::RefereeOptions refereeOptions;
  sim::Referee referee;
  MatchNetwork network;
  hal::bridge::Server bridge;
  std::vector<bool> external;   // per world index: a firmware process over the bridge
  std::vector<Player> players;  // in world index order: red 1..N, then blue 1..N
};

// Puts both teams on the field at their kick-off poses: a sim backend each, with the firmware
// in-process unless the robot's slot is external.
void addPlayers(Match& match, const MatchConfigs& configs, const MatchOptions& o);

}  // namespace trot::tools
