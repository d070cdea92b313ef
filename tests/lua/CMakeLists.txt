# Lua behaviour tests: scripts and scripted worlds run through the behave runner with --check
# (the world file's `expect` list), plus luacheck over every behaviour script.
add_executable(trot_lua_behave ${CMAKE_CURRENT_LIST_DIR}/behave_main.cpp)
target_link_libraries(trot_lua_behave PRIVATE trot_behaviors CLI11::CLI11)
trot_apply_warnings(trot_lua_behave)

set(TROT_LUA_TESTS ${CMAKE_CURRENT_LIST_DIR})
# trot_lua_test(<name> <script> <root> <ticks> <world.yaml>)
function(trot_lua_test name script root ticks world)
  add_test(NAME lua.${name}
    COMMAND trot_lua_behave ${TROT_LUA_TESTS}/${script} --root ${root} --ticks ${ticks}
            --world ${TROT_LUA_TESTS}/${world} --lib ${CMAKE_SOURCE_DIR}/behaviors/lua --check)
endfunction()

trot_lua_test(report_example report_example.lua foo 6 report_example.yaml)
trot_lua_test(combo_and_nonstop combo_test.lua strategy 12 combo_test.yaml)
trot_lua_test(error_unknown_state errors_test.lua unknownState 2 errors_unknown_state.yaml)
trot_lua_test(potential_fields potential_test.lua check 2 check_only.yaml)
trot_lua_test(formations formations_test.lua check 2 check_only.yaml)
trot_lua_test(attacker_approach_shoot team_test.lua attackerTeam 150 attacker_shoot.yaml)
trot_lua_test(defender_half_line team_test.lua defenderTeam 200 defender_half_line.yaml)
trot_lua_test(goalie_guard_combo team_test.lua goalieTeam 60 goalie_guard.yaml)
trot_lua_test(role_allocation team_test.lua attackerTeam 4 role_allocation.yaml)
trot_lua_test(ball_outvoted team_test.lua attackerTeam 2 ball_outvoted.yaml)
trot_lua_test(defender_chaser team_test.lua defenderTeam 4 defender_chaser.yaml)
trot_lua_test(no_comm_fallback team_test.lua supporterTeam 100 no_comm_fallback.yaml)
trot_lua_test(strategy_switching team_test.lua attackerTeam 3 strategy_switching.yaml)
trot_lua_test(penalty_atmax team_test.lua penaltyTeam 120 penalty_atmax.yaml)

find_program(TROT_LUACHECK luacheck)
if(TROT_LUACHECK)
  add_test(NAME behaviors.luacheck COMMAND ${TROT_LUACHECK} --no-color --config ${CMAKE_SOURCE_DIR}/behaviors/lua/.luacheckrc .
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/behaviors/lua)
  add_test(NAME lua.luacheck COMMAND ${TROT_LUACHECK} --no-color --config ${TROT_LUA_TESTS}/.luacheckrc .
    WORKING_DIRECTORY ${TROT_LUA_TESTS})
endif()

# behaviors/API.md must be what the bindings generate.
add_test(NAME behaviors.api_reference
  COMMAND ${CMAKE_COMMAND} -DGEN=$<TARGET_FILE:trot_lua_behave> -DDOC=${CMAKE_SOURCE_DIR}/behaviors/API.md
          -P ${TROT_LUA_TESTS}/api_reference_check.cmake)
