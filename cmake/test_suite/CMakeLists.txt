# One unit-test suite, added by trot_test_suite() in its own directory scope: ctest gives the
# directory's labels ("unit" and the area) to every test gtest_discover_tests finds. Its
# PROPERTIES LABELS cannot carry two labels (the module splits the list into separate properties).
add_executable(trot_tests_${trot_suite_area} ${trot_suite_sources})
target_link_libraries(trot_tests_${trot_suite_area} PRIVATE ${trot_suite_deps} GTest::gtest GTest::gtest_main
                                                            GTest::gmock)
target_include_directories(trot_tests_${trot_suite_area} PRIVATE ${trot_suite_tests_dir}/support)
target_compile_definitions(trot_tests_${trot_suite_area} PRIVATE
  TROT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TROT_BINARY_DIR="${CMAKE_BINARY_DIR}"
  TROT_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
trot_apply_warnings(trot_tests_${trot_suite_area})
set_property(DIRECTORY PROPERTY LABELS unit ${trot_suite_area})
# The tests run in this directory's build folder (a WORKING_DIRECTORY here would drop the
# directory's labels in ctest 3.25).
gtest_discover_tests(trot_tests_${trot_suite_area} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
