# The soak test, short (tests/soak/soak.py; the figures come from a run of 10 minutes or more:
# tests/soak/README.md). Real time, a flood and the sim: alone on the machine (RUN_SERIAL).
if(NOT TROT_HOST_TOOLS)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME soak.short
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/soak.py --bin ${CMAKE_BINARY_DIR}/bin --seconds 45
                   --swap-s 1.5 --flood-rate 20000 --warmup-s 14)
  set_tests_properties(soak.short PROPERTIES LABELS "soak" RUN_SERIAL TRUE TIMEOUT 240)
endif()
