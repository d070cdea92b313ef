# behaviors: the Lua host (sandbox, budgets, bindings, hot reload); the Lua library lives in lua/.
trot_library(NAME trot_behaviors LAYER stage DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS trot_framework PkgConfig::LUA
  PRIVATE_DEPS spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(trot_behaviors PRIVATE
  TROT_BEHAVIORS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/lua"
  TROT_BEHAVIORS_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/share/trot/behaviors")
install(DIRECTORY lua/ DESTINATION share/trot/behaviors FILES_MATCHING PATTERN "*.lua")
