#pragma once
// The runner behind `trot behave SCRIPT.lua --root NAME --ticks N [--world WORLD.yaml]`: runs a
// script against a scripted world and prints one JSON line per tick,
//   {"tick": n, "behavior": name, "state": s, "calls": [...], "output": [...], "requests": {...}}
// or, for a failing tick (tick 0: loading), {"tick": n, "error": msg, "file": f, "line": l, ...}.
// With check, the world file's `expect` list is asserted: each entry names `tick: n` or
// `ticks: [a, b]` and fields that must match the tick's line (objects match as subsets; a value
// {gt: x}, {lt: x}, {ne: x}, {contains: s} or {abs_lt: x} compares instead).
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "trot/behaviors/lua_engine.hpp"

namespace trot::behaviors {

struct BehaveOptions {
  std::string script;
  std::string root;
  int ticks = 1;
  std::string world;                 // YAML file; empty: a default world (ball unseen, playing)
  std::vector<std::string> libDirs;  // where the core and library live; empty: the shipped folder
  bool check = false;
  std::uint64_t seed = 1;
  EngineLimits limits;
};

// Returns the exit code: 0 all ticks ran (and all checks passed), 1 otherwise, 2 bad input.
int runBehave(const BehaveOptions& options, std::ostream& out);

// The API reference (behaviors/API.md), generated from the binding tables.
std::string apiReferenceMarkdown();

nlohmann::ordered_json requestsJson(const Requests& requests);
nlohmann::ordered_json errorJson(int tick, const ScriptError& error);

}  // namespace trot::behaviors
