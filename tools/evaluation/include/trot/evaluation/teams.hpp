#pragma once
// Who plays a match or a series. A team is named by one word on the command line:
//   lua          the Lua team of this checkout (behaviors/lua)
//   chaser       the built-in trivial chaser
//   baseline     the frozen baseline team: the Lua team at the revision data/baseline/baseline.yaml
//                names
//   rev:REV      the Lua team at a git revision of this repository (behaviors/lua of REV,
//                extracted with git archive)
//   DIR          a folder of Lua behaviours (a copy of behaviors/lua, changed)
// A revision is extracted into a folder of its own, once, and then plays as a folder.
#include <filesystem>
#include <string>
#include <vector>

namespace trot::evaluation {

struct Team {
  std::string spec;       // as given
  std::string engine;     // behavior.engine: lua or chaser
  std::string behaviors;  // folder or rev:REV; empty: this checkout's behaviors/lua
};

// Throws std::invalid_argument for a spec that names nothing playable.
Team parseTeam(const std::string& spec);

// The revision data/baseline/baseline.yaml names (its `commit`); throws std::runtime_error when
// the file is missing or names none.
std::string baselineRevision();

// The folder a team's behaviours are in: a folder spec as it is (absolute), a revision extracted
// under `into` (into/behaviors-REV, replaced if it is there). Throws std::runtime_error when git
// cannot give the revision.
std::string behaviorsFolder(const std::string& behaviors, const std::filesystem::path& into);

// The `trot match` options that make `team` play as `colour` ("red" or "blue"), with any
// revision already extracted under `into`.
std::vector<std::string> matchArguments(const Team& team, const std::string& colour, const std::filesystem::path& into);

}  // namespace trot::evaluation
