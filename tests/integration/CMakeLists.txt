# Integration tests: whole programs against the simulator.
# trot_script_test(<name> <script> <timeout s> <labels>): the script run with the host `trot` CLI
# and the further arguments.
function(trot_script_test name script timeout labels)
  add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:trot> ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout})
endfunction()

if(TROT_HOST_TOOLS)
  trot_script_test(integration.match_same_seed match_same_seed.sh 600 integration)
  trot_script_test(integration.match_gc_silence match_gc_silence.sh 300 integration)
  trot_script_test(integration.main_job_default_match main_job.sh 900 integration)
endif()
# Hardware in the loop: the real trot-firmware binary over the bridge against `trot match`.
if(TROT_HOST_TOOLS)
  foreach(hil match robot_lost failures view)
    trot_script_test(hil.${hil} hil_${hil}.sh 300 "integration;hil" $<TARGET_FILE:trot-firmware>)
  endforeach()
endif()
# The same with the cross-built firmware under qemu-user (robot builds; toolchain/cross-test.sh
# runs ctest -L hil there). Needs the host `trot` CLI (TROT_HOST_BIN, default build/host/bin).
if(CMAKE_CROSSCOMPILING AND CMAKE_CROSSCOMPILING_EMULATOR)
  set(TROT_HOST_BIN "${CMAKE_SOURCE_DIR}/build/host/bin" CACHE PATH "folder of the host-built trot CLI")
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " trot_emulator)
  add_test(NAME hil.target_firmware
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_target.sh ${TROT_HOST_BIN}/trot "${trot_emulator} $<TARGET_FILE:trot-firmware>")
  set_tests_properties(hil.target_firmware PROPERTIES LABELS "hil" TIMEOUT 600)
endif()
if(TROT_HOST_TOOLS)
  trot_script_test(integration.experiment_localization experiment_localization.sh 300 integration)
  trot_script_test(integration.experiment_trap experiment_trap.sh 300 integration)
  trot_script_test(integration.drill_pass drill_pass.sh 600 integration)
  # The labelling tool driven by --script, with its window under Xvfb and headless; the masks it
  # writes are read back and checked (xvfb-run comes from toolchain/install-deps.sh).
  find_program(TROT_XVFB_RUN xvfb-run)
  add_executable(trot_test_label_tool label_tool_test.cpp)
  target_link_libraries(trot_test_label_tool PRIVATE GTest::gtest ${OpenCV_LIBS})
  target_include_directories(trot_test_label_tool PRIVATE ${OpenCV_INCLUDE_DIRS})
  trot_apply_warnings(trot_test_label_tool)
  add_dependencies(trot_test_label_tool trot)
  add_test(NAME integration.label_tool
           COMMAND trot_test_label_tool $<TARGET_FILE:trot> "${TROT_XVFB_RUN}")
  set_tests_properties(integration.label_tool PROPERTIES LABELS "integration" TIMEOUT 120)
endif()
if(TROT_HOST_TOOLS)
  trot_script_test(integration.log_show log_show.sh 120 integration $<TARGET_FILE:trot-firmware>)
  trot_script_test(integration.venue_light_switch venue_light_switch.sh 300 "integration;vision"
                   ${CMAKE_SOURCE_DIR}/data/venues/hall_b.yaml)
  trot_script_test(integration.label_plan label_plan.sh 300 "integration;vision"
                   ${CMAKE_SOURCE_DIR}/data/venues/hall_b.yaml)
endif()
# The robot on a robot network (two network namespaces): broadcasts heard, return data by unicast.
if(TROT_HOST_TOOLS)
  trot_script_test(integration.robot_network robot_network.sh 120 "integration;network" $<TARGET_FILE:trot-firmware>
                   ${CMAKE_SOURCE_DIR})
  set_tests_properties(integration.robot_network PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL ON)
endif()
# The live view and the replay in the browser's place (their HTTP API): hot edits reported within
# 1 s, a rejected edit with file:line; a finished match served from its folder.
if(TROT_HOST_TOOLS)
  find_program(TROT_PYTHON3 python3 REQUIRED)
  add_test(NAME integration.view_live
           COMMAND ${TROT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/view_live.py $<TARGET_FILE:trot> ${CMAKE_SOURCE_DIR})
  add_test(NAME integration.view_replay COMMAND ${TROT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/view_replay.py $<TARGET_FILE:trot>)
  add_test(NAME integration.view_firmware
           COMMAND ${TROT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/view_firmware.py $<TARGET_FILE:trot-firmware>)
  set_tests_properties(integration.view_live integration.view_replay integration.view_firmware PROPERTIES
                       LABELS "integration;view" TIMEOUT 300)
endif()
# The same page in headless Chromium (chromium and chromium-driver from toolchain/install-deps.sh;
# skipped without them); the screenshot stays in the build folder.
if(TROT_HOST_TOOLS)
  add_test(NAME integration.view_browser
           COMMAND ${TROT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/view_browser.py $<TARGET_FILE:trot> ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/view_browser.png)
  set_tests_properties(integration.view_browser PROPERTIES LABELS "integration;view" TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
