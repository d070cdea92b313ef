# Fuzz targets: every <name>_fuzz.cpp defines LLVMFuzzerTestOneInput. With -DTROT_FUZZ=ON and
# clang (the host-fuzz preset, which instruments every library for coverage) they are real
# libFuzzer binaries, and ctest runs each for TROT_FUZZ_SECONDS from its corpus; otherwise they
# link a small seeded driver that replays the corpus (corpus/<name>/) and then mutates it, and
# ctest runs them as regression tests. toolchain/fuzz.sh runs them all for longer.
# The host-fuzz preset passes -Wno-pass-failed: the sanitizers' instrumentation keeps clang's
# vectorizer from the loops `#pragma omp simd` marks (worldmodel), which the other builds vectorize.
set(TROT_FUZZ_SECONDS 10 CACHE STRING "seconds ctest runs each libFuzzer target (host-fuzz)")
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
add_custom_target(fuzz_targets)
foreach(source ${fuzz_sources})
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" name ${stem})
  if(name STREQUAL "venue" AND NOT TARGET trot_sim)
    continue()  # venue files are the simulator's: host builds only
  endif()
  set(target fuzz_${name})
  if(TROT_FUZZ)
    add_executable(${target} ${source})
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    # New inputs go to the build tree's corpus; the source tree's is read only.
    set(found ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
    file(MAKE_DIRECTORY ${found})
    add_test(NAME fuzz.${name}
             COMMAND ${target} -max_total_time=${TROT_FUZZ_SECONDS} -rss_limit_mb=2048 -print_final_stats=1
                     ${found} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  else()
    add_executable(${target} ${source} driver.cpp)
    add_test(NAME fuzz.${name}
             COMMAND ${target} --corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} --iterations 20000 --seed 1)
  endif()
  set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz")
  add_dependencies(fuzz_targets ${target})
  target_link_libraries(${target} PRIVATE trot_firmware trot_vision trot_worldmodel trot_motion trot_behaviors trot_experiments trot_hal PkgConfig::LUA)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR})
  if(TARGET trot_sim)
    target_link_libraries(${target} PRIVATE trot_sim)
  endif()
  target_compile_definitions(${target} PRIVATE TROT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  trot_apply_warnings(${target})
endforeach()
