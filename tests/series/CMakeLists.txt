# The series engines (tools/series). Without a cluster (labels series, unit): the local process
# pool, the Slurm engine's files and refusals, the progress bar. Against a Slurm cluster on this
# machine (labels series, slurm): the same matches on both engines with identical outputs, the
# retry, a refused submission. The cluster is a ctest fixture: toolchain/slurm-local.sh starts it
# unless one runs already in TROT_SLURM_DIR (.ci/run starts it first), and stops it only if the
# fixture started it.
if(NOT TROT_HOST_TOOLS)
  return()
endif()
set(trot_slurm_default_dir /tmp/trot-slurm)
if(DEFINED ENV{TROT_SLURM_DIR})
  set(trot_slurm_default_dir $ENV{TROT_SLURM_DIR})
endif()
set(TROT_SLURM_DIR ${trot_slurm_default_dir} CACHE PATH "folder of the local Slurm cluster the tests use")

set_property(DIRECTORY PROPERTY LABELS series)

add_executable(trot_tests_series local_engine_test.cpp slurm_files_test.cpp progress_bar_test.cpp)
target_link_libraries(trot_tests_series PRIVATE trot_series GTest::gtest GTest::gtest_main)
target_include_directories(trot_tests_series PRIVATE ${CMAKE_SOURCE_DIR}/tools/series/src)
trot_apply_warnings(trot_tests_series)
gtest_discover_tests(trot_tests_series DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_executable(trot_tests_series_slurm slurm_engine_test.cpp)
target_link_libraries(trot_tests_series_slurm PRIVATE trot_series GTest::gtest GTest::gtest_main
                                                      nlohmann_json::nlohmann_json)
target_compile_definitions(trot_tests_series_slurm PRIVATE TROT_BIN="$<TARGET_FILE:trot>")
trot_apply_warnings(trot_tests_series_slurm)
add_dependencies(trot_tests_series_slurm trot)

set(trot_slurm_fixture bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_fixture.sh)
set(trot_slurm_args ${CMAKE_SOURCE_DIR}/toolchain/slurm-local.sh ${TROT_SLURM_DIR}
                    ${CMAKE_CURRENT_BINARY_DIR}/slurm-started-by-ctest)
add_test(NAME series.slurm_cluster_start COMMAND ${trot_slurm_fixture} setup ${trot_slurm_args})
add_test(NAME series.slurm_cluster_stop COMMAND ${trot_slurm_fixture} cleanup ${trot_slurm_args})
set_tests_properties(series.slurm_cluster_start PROPERTIES FIXTURES_SETUP trot_slurm LABELS slurm TIMEOUT 120)
set_tests_properties(series.slurm_cluster_stop PROPERTIES FIXTURES_CLEANUP trot_slurm LABELS slurm TIMEOUT 60)
gtest_discover_tests(trot_tests_series_slurm DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slurm FIXTURES_REQUIRED trot_slurm
                     ENVIRONMENT SLURM_CONF=${TROT_SLURM_DIR}/slurm.conf TIMEOUT 300)

# `trot series` through the cluster and on the process pool: identical series.json.
add_test(NAME series.trot_series_engines_identical
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/series_engines_test.sh $<TARGET_FILE:trot>
                 ${CMAKE_CURRENT_BINARY_DIR}/trot-series-engines)
set_tests_properties(series.trot_series_engines_identical PROPERTIES LABELS slurm FIXTURES_REQUIRED trot_slurm
                     ENVIRONMENT SLURM_CONF=${TROT_SLURM_DIR}/slurm.conf TIMEOUT 900)

# `trot experiment trap` with its seeds as local processes and as a Slurm job array: the same
# outputs as its threads.
add_test(NAME series.experiment_trap_local
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiment_trap_engines_test.sh $<TARGET_FILE:trot>
                 ${CMAKE_CURRENT_BINARY_DIR}/trot-trap-local local)
set_tests_properties(series.experiment_trap_local PROPERTIES LABELS "unit" TIMEOUT 600)
add_test(NAME series.experiment_trap_slurm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiment_trap_engines_test.sh $<TARGET_FILE:trot>
                 ${CMAKE_CURRENT_BINARY_DIR}/trot-trap-slurm slurm)
set_tests_properties(series.experiment_trap_slurm PROPERTIES LABELS slurm FIXTURES_REQUIRED trot_slurm
                     ENVIRONMENT SLURM_CONF=${TROT_SLURM_DIR}/slurm.conf TIMEOUT 900)

# The papers' experiments (trot experiment positioning, trot experiment strategies), small.
add_test(NAME series.experiments_small
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiments_test.sh $<TARGET_FILE:trot>
                 ${CMAKE_CURRENT_BINARY_DIR}/trot-experiments)
set_tests_properties(series.experiments_small PROPERTIES LABELS "unit" TIMEOUT 600)
