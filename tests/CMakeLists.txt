# tests: unit suites per area (tests/unit/<area>/*.cpp, one executable each), integration and
# hardware-in-the-loop tests (tests/integration), fuzz targets (tests/fuzz).
trot_test_suite(framework DEPS trot_framework)
trot_test_suite(platform DEPS trot_hal)
trot_test_suite(vision DEPS trot_vision trot_firmware)
trot_test_suite(audio DEPS trot_audio)
trot_test_suite(motion DEPS trot_motion trot_firmware)
trot_test_suite(worldmodel DEPS trot_worldmodel trot_experiments trot_firmware)
trot_test_suite(behaviors DEPS trot_behaviors trot_firmware)
if(TROT_HOST_TOOLS)
  # These run the firmware against the simulator, which robot builds do not have.
  trot_test_suite(firmware DEPS trot_firmware trot_sim)
  trot_test_suite(sim DEPS trot_sim trot_firmware)
  trot_test_suite(tools DEPS trot_firmware trot_sim)
  trot_test_suite(evaluation DEPS trot_evaluation)
  trot_test_suite(view DEPS trot_view trot_firmware trot_sim PkgConfig::HTTPLIB)
endif()
if(TARGET trot_tests_firmware)
  add_dependencies(trot_tests_firmware trot-firmware)  # the CLI and SIGKILL tests run the binary
endif()

# The allocation test replaces global operator new, so it gets an executable of its own.
if(TROT_HOST_TOOLS)
  add_executable(trot_test_allocations allocation/allocation_test.cpp)
  target_link_libraries(trot_test_allocations PRIVATE trot_firmware trot_sim GTest::gtest)
  target_include_directories(trot_test_allocations PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  trot_apply_warnings(trot_test_allocations)
  add_test(NAME allocations.no_heap_in_loops COMMAND trot_test_allocations)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/integration/CMakeLists.txt)
  add_subdirectory(integration)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
if(TARGET trot)
  # docs/parameters.md must be what `trot parameters` prints (the target parameters_doc rewrites it).
  add_test(NAME docs.parameters COMMAND trot parameters --check ${CMAKE_SOURCE_DIR}/docs/parameters.md)
endif()
add_subdirectory(layering)  # include lines against the layers
add_subdirectory(lua)  # Lua behaviour tests and luacheck (behaviours owner)
add_subdirectory(deploy)  # deploy tests against a stand-in robot (toolchain owner)
add_subdirectory(series)  # the series engines: local process pool and Slurm job arrays
add_subdirectory(docs)  # no dates or commit hashes in docs and comments
add_subdirectory(soak)  # the firmware in real time against hostile scripts and a flood
