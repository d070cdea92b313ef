#include <filesystem>

#include "trot/behaviors/lua_behavior.hpp"

namespace trot::behaviors {

void declareBehaviorConfig(ConfigSchema& s) {
  param::declare<param::Text>(s, "behavior.engine", "lua", param::range("lua", "builtin", "chaser"), "",
                              "which behaviour runs: the Lua behaviours, the built-in head scan, or the built-in "
                              "trivial chaser");
  param::declare<param::Text>(s, "behavior.lua.dir", "", param::range(), "",
                              "behaviour folder, unless --behaviors names one (empty: behaviors/lua of the source "
                              "tree if it exists, else <prefix>/share/trot/behaviors)");
  param::declare<LuaBehaviorSettings>(s);
  param::declare<EngineLimits>(s);
  param::declare<TrapPlaySettings>(s);
}

std::string defaultBehaviorsDir() {
  std::error_code ec;
  if (std::filesystem::is_directory(TROT_BEHAVIORS_SOURCE_DIR, ec)) return TROT_BEHAVIORS_SOURCE_DIR;
  return TROT_BEHAVIORS_INSTALL_DIR;
}

LuaBehaviorSettings luaBehaviorSettings(const Config& config, const std::string& behaviorsDirOption, std::uint64_t seed) {
  auto s = param::load<LuaBehaviorSettings>(config);
  s.folder = !behaviorsDirOption.empty()                     ? behaviorsDirOption
             : !config.getString("behavior.lua.dir").empty() ? config.getString("behavior.lua.dir")
                                                             : defaultBehaviorsDir();
  param::load(config, s.limits);
  param::load(config, s.trap);
  s.seed = seed;
  return s;
}

}  // namespace trot::behaviors
