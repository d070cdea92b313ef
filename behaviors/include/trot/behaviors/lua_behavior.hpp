#pragma once
// The cognition module "LuaBehavior": runs one tick of the Lua behaviours per decision cycle,
// watches the folder for edits and swaps in new code between ticks, falls back to a safe
// behaviour (stand, scan for the ball) when a tick fails, and reports under "lua" in --stats.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "trot/behaviors/lua_engine.hpp"
#include "trot/behaviors/trap_play.hpp"
#include "trot/framework/config.hpp"
#include "trot/framework/module.hpp"
#include "trot/framework/pipeline.hpp"

namespace trot::behaviors {

// The module's configurable settings (docs/parameters.md#behavior); the folder and the seed come
// from luaBehaviorSettings' other arguments.
#define TROT_LUA_BEHAVIOR_PARAMETERS(P)                                                             \
  P(param::Text, entry, "behavior.lua.entry", "main.lua", (), "",                                   \
    "script loaded after the core, relative to the behaviour folder")                               \
  P(param::Text, root, "behavior.lua.root", "team", (), "",                                         \
    "behaviour or strategy function that each decision cycle runs")                                 \
  P(param::Bool, hotReload, "behavior.lua.hot_reload", true, (), "",                                \
    "watch the behaviour folder (inotify) and swap in edited code between ticks")                   \
  P(param::Double, errorLogIntervalS, "behavior.lua.error_log_interval_s", 2.0, (0.0, 3600.0), "s", \
    "at most one Lua error line in the log per this much game time")                                \
  P(param::Bool, logStatsAtExit, "behavior.lua.log_stats_at_exit", false, (), "",                   \
    "log the Lua statistics (tick p50, p99 and max, errors, heap) at warn level when the robot stops")

struct LuaBehaviorSettings {
  TROT_PARAMETERS(LuaBehaviorSettings, TROT_LUA_BEHAVIOR_PARAMETERS)
  std::string folder;  // the behaviour folder; require resolves inside it
  EngineLimits limits;
  TrapPlaySettings trap;
  std::uint64_t seed = 1;
};

// Config keys of the behaviour engine (behavior.engine, behavior.lua.*).
void declareBehaviorConfig(ConfigSchema& schema);
// The folder: --behaviors DIR if given, else behavior.lua.dir, else the source tree's or the
// installed behaviors/lua.
LuaBehaviorSettings luaBehaviorSettings(const Config& config, const std::string& behaviorsDirOption, std::uint64_t seed);
std::string defaultBehaviorsDir();

// The module reads each world representation only where the loop has a writer of it (an optional
// read); without one the script sees defaults.
std::unique_ptr<Module> makeLuaBehavior(const LuaBehaviorSettings& settings);

}  // namespace trot::behaviors
