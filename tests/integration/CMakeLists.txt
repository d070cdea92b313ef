# Integration tests: whole programs against the simulator.
if(TROT_HOST_TOOLS)
  add_test(NAME integration.match_same_seed
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/match_same_seed.sh $<TARGET_FILE:trot>)
  set_tests_properties(integration.match_same_seed PROPERTIES LABELS "integration" TIMEOUT 600)
endif()
if(TROT_HOST_TOOLS)
  add_test(NAME integration.match_gc_silence
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/match_gc_silence.sh $<TARGET_FILE:trot>)
  set_tests_properties(integration.match_gc_silence PROPERTIES LABELS "integration" TIMEOUT 300)
endif()
if(TROT_HOST_TOOLS)
  add_test(NAME integration.main_job_default_match
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/main_job.sh $<TARGET_FILE:trot>)
  set_tests_properties(integration.main_job_default_match PROPERTIES LABELS "integration" TIMEOUT 900)
endif()
# Hardware in the loop: the real trot-firmware binary over the bridge against `trot match`.
if(TROT_HOST_TOOLS)
  foreach(hil match robot_lost failures)
    add_test(NAME hil.${hil}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_${hil}.sh $<TARGET_FILE:trot> $<TARGET_FILE:trot-firmware>)
    set_tests_properties(hil.${hil} PROPERTIES LABELS "integration;hil" TIMEOUT 300)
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
  add_test(NAME integration.experiment_localization
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiment_localization.sh $<TARGET_FILE:trot>)
  set_tests_properties(integration.experiment_localization PROPERTIES LABELS "integration" TIMEOUT 300)
endif()
if(TROT_HOST_TOOLS)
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
  add_test(NAME integration.log_show
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/log_show.sh $<TARGET_FILE:trot> $<TARGET_FILE:trot-firmware>)
  set_tests_properties(integration.log_show PROPERTIES LABELS "integration" TIMEOUT 120)
endif()
