#include <filesystem>

#include "trot/behaviors/lua_behavior.hpp"

namespace trot::behaviors {

void declareBehaviorConfig(ConfigSchema& s) {
  s.addString("behavior.engine", "lua", {"lua", "builtin", "chaser"},
              "which behaviour runs: the Lua behaviours, the built-in head scan, or the built-in trivial chaser");
  s.addString("behavior.lua.dir", "", {}, "behaviour folder (empty: --behaviors DIR, else the shipped behaviors/lua)");
  s.addString("behavior.lua.entry", "main.lua", {}, "script loaded after the core, relative to the folder");
  s.addString("behavior.lua.root", "team", {}, "behaviour or strategy function each decision cycle runs");
  s.addInt("behavior.lua.memory_kib", 8192, 256, 262144, "cap of the Lua heap (capped allocator)");
  s.addInt("behavior.lua.tick_instructions", 500000, 1000, 1000000000, "Lua instructions one tick may run before it is aborted");
  s.addInt("behavior.lua.tick_wall_us", 20000, 100, 10000000, "cost-clock time one tick may take before it is aborted");
  s.addInt("behavior.lua.load_instructions", 50000000, 1000, 2000000000, "instruction budget of loading the scripts");
  s.addInt("behavior.lua.load_wall_us", 500000, 1000, 60000000, "cost-clock budget of loading the scripts");
  s.addBool("behavior.lua.hot_reload", true, "watch the folder (inotify) and swap in edited code between ticks");
  s.addDouble("behavior.lua.error_log_interval_s", 2.0, 0.0, 3600.0, "at most one Lua error log line per this much game time");
  s.addBool("behavior.lua.log_stats_at_exit", false,
            "log the lua stats (tick p50/p99/max, errors, heap) at warn level when the robot stops (match figures)");
  s.addInt("stage.LuaBehavior.budget_us", 2000, 10, 1000000, "budget of the Lua behaviour stage");
}

std::string defaultBehaviorsDir() {
  std::error_code ec;
  if (std::filesystem::is_directory(TROT_BEHAVIORS_SOURCE_DIR, ec)) return TROT_BEHAVIORS_SOURCE_DIR;
  return TROT_BEHAVIORS_INSTALL_DIR;
}

LuaBehaviorSettings luaBehaviorSettings(const Config& config, const std::string& behaviorsDirOption, std::uint64_t seed) {
  LuaBehaviorSettings s;
  s.folder = !behaviorsDirOption.empty()                     ? behaviorsDirOption
             : !config.getString("behavior.lua.dir").empty() ? config.getString("behavior.lua.dir")
                                                             : defaultBehaviorsDir();
  s.entry = config.getString("behavior.lua.entry");
  s.root = config.getString("behavior.lua.root");
  s.limits.memoryBytes = static_cast<std::size_t>(config.getInt("behavior.lua.memory_kib")) * 1024U;
  s.limits.tickInstructions = static_cast<std::uint64_t>(config.getInt("behavior.lua.tick_instructions"));
  s.limits.tickWallUs = config.getInt("behavior.lua.tick_wall_us");
  s.limits.loadInstructions = static_cast<std::uint64_t>(config.getInt("behavior.lua.load_instructions"));
  s.limits.loadWallUs = config.getInt("behavior.lua.load_wall_us");
  s.hotReload = config.getBool("behavior.lua.hot_reload");
  s.errorLogIntervalS = config.getDouble("behavior.lua.error_log_interval_s");
  s.logStatsAtExit = config.getBool("behavior.lua.log_stats_at_exit");
  s.seed = seed;
  return s;
}

}  // namespace trot::behaviors
