# behaviors: the Lua host (sandbox, budgets, bindings, hot reload); the Lua library lives in lua/.
trot_library(NAME trot_behaviors DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS trot_framework PkgConfig::LUA)
