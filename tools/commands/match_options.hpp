#pragma once
// What `trot match` is asked to play: the command line, shared by the files of the match.
#include <algorithm>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "trot/protocol/gamecontroller.hpp"

namespace trot::tools {

struct MatchOptions {
  std::uint64_t seed = 1;
  double minutes = 1.0;
  bool realtime = false;
  std::string out = "match_out";
  double teamLoss = 0.0;
  double gcSilenceAfter = -1.0;  // failure injection: the GameController goes silent (s of sim time)
  int players = 4;
  std::vector<std::string> overrides;
  std::vector<std::string> failures;  // --failure specs (match_failures.hpp)
  double teamLatencyMs = 0.0;
  int gameControllerPort = protocol::gc::kDataPort;
  int returnPort = protocol::gc::kReturnPort;
  int teamPortBase = 10000;
  // Hardware in the loop: this many robots are firmware processes over the bridge.
  int external = 0;
  std::string listen = "unix:/tmp/trot-bridge.sock";
  int bridgeTimeoutMs = 2000;
  double waitSeconds = 60.0;
  std::string redStrategy = "lua";  // lua: the Lua behaviours; chaser: the built-in trivial chaser
  std::string blueStrategy = "lua";
  // A Lua team's behaviour folder, or rev:REV (that revision's behaviors/lua, extracted under
  // `out`); empty: this checkout's.
  std::string redBehaviors;
  std::string blueBehaviors;
  // Player 1 stands still in its goal (NUbots' experiments: more goals, the same for both teams).
  bool redStationaryKeeper = false;
  bool blueStationaryKeeper = false;
  // The live view's address (HOST:PORT; empty: none) and how long it stays up after full time.
  // Which in-process robots keep a cycle log in `out` (red1.log, blue2.log, ...): red 1 only, every
  // one (for the replay of the robots' beliefs in `trot view`), or none.
  std::string robotLogs = "red1";
  std::string view;
  double viewHoldS = 0.0;
  int threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));  // for the per-robot phase
};

}  // namespace trot::tools
