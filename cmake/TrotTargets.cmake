# Shared helpers so each top-level folder declares its library in a few lines.

set(TROT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
                  -Wcast-align -Woverloaded-virtual)

function(trot_apply_warnings target)
  target_compile_options(${target} PRIVATE ${TROT_WARNINGS})
endfunction()

# trot_library(NAME <target> DIR <folder> [DEPS ...] [PRIVATE_DEPS ...] [EXCLUDE <regex>])
# Sources: every .cpp under <folder>/src; public headers: <folder>/include only.
function(trot_library)
  cmake_parse_arguments(ARG "" "NAME;DIR;EXCLUDE" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${ARG_DIR}/src/*.cpp)
  if(ARG_EXCLUDE)
    list(FILTER sources EXCLUDE REGEX "${ARG_EXCLUDE}")
  endif()
  if(NOT sources)
    message(FATAL_ERROR "${ARG_NAME}: no sources under ${ARG_DIR}/src")
  endif()
  add_library(${ARG_NAME} STATIC ${sources})
  target_include_directories(${ARG_NAME} PUBLIC ${ARG_DIR}/include PRIVATE ${ARG_DIR}/src)
  target_link_libraries(${ARG_NAME} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  trot_apply_warnings(${ARG_NAME})
endfunction()

# trot_test_suite(<area> [DEPS ...]): tests/unit/<area>/*.cpp -> trot_tests_<area>
function(trot_test_suite area)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${area}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(trot_tests_${area} ${sources})
  target_link_libraries(trot_tests_${area} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(trot_tests_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(trot_tests_${area} PRIVATE
    TROT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TROT_BINARY_DIR="${CMAKE_BINARY_DIR}"
    TROT_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  trot_apply_warnings(trot_tests_${area})
  gtest_discover_tests(trot_tests_${area} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;${area}")
endfunction()
