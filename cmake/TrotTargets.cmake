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

# trot_test_suite(<area> [DEPS ...]): tests/unit/<area>/*.cpp -> trot_tests_<area>, its tests
# labelled "unit" and <area> (ctest -L worldmodel)
function(trot_test_suite area)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${area}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(trot_suite_area ${area})
  set(trot_suite_sources ${sources})
  set(trot_suite_deps ${ARG_DEPS})
  set(trot_suite_tests_dir ${CMAKE_CURRENT_SOURCE_DIR})
  add_subdirectory(${CMAKE_CURRENT_FUNCTION_LIST_DIR}/test_suite ${CMAKE_CURRENT_BINARY_DIR}/unit_${area})
endfunction()
