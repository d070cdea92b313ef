#pragma once
// The cognition module "LuaBehavior": runs one tick of the Lua behaviours per decision cycle,
// watches the folder for edits and swaps in new code between ticks, falls back to a safe
// behaviour (stand, scan for the ball) when a tick fails, and reports under "lua" in --stats.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "trot/behaviors/lua_engine.hpp"
#include "trot/framework/config.hpp"
#include "trot/framework/module.hpp"
#include "trot/framework/pipeline.hpp"

namespace trot::behaviors {

struct LuaBehaviorSettings {
  std::string folder;              // the behaviour folder; require resolves inside it
  std::string entry = "main.lua";  // relative to folder
  std::string root = "team";
  EngineLimits limits;
  std::uint64_t seed = 1;
  bool hotReload = true;
  double errorLogIntervalS = 2.0;  // at most one error line per this much game time
  bool logStatsAtExit = false;     // warn-level line with the lua stats when the module ends
};

// Config keys of the behaviour engine (behavior.engine, behavior.lua.*, the stage budget).
void declareBehaviorConfig(ConfigSchema& schema);
// The folder: --behaviors DIR if given, else behavior.lua.dir, else the source tree's or the
// installed behaviors/lua.
LuaBehaviorSettings luaBehaviorSettings(const Config& config, const std::string& behaviorsDirOption, std::uint64_t seed);
std::string defaultBehaviorsDir();

// The module reads each world representation only where the loop has a writer of it (an optional
// read); without one the script sees defaults.
std::unique_ptr<Module> makeLuaBehavior(const LuaBehaviorSettings& settings);

}  // namespace trot::behaviors
