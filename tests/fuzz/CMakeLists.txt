# Fuzz targets: every <name>_fuzz.cpp defines LLVMFuzzerTestOneInput. With -DTROT_FUZZ=ON and
# clang they are real libFuzzer binaries; otherwise they link a small seeded driver that replays
# the corpus (corpus/<name>/) and then mutates it, and ctest runs them as regression tests.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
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
  else()
    add_executable(${target} ${source} driver.cpp)
    add_test(NAME fuzz.${name}
             COMMAND ${target} --corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} --iterations 20000 --seed 1)
    set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz")
  endif()
  target_link_libraries(${target} PRIVATE trot_firmware trot_vision trot_worldmodel trot_motion trot_behaviors trot_experiments trot_hal)
  if(TARGET trot_sim)
    target_link_libraries(${target} PRIVATE trot_sim)
  endif()
  target_compile_definitions(${target} PRIVATE TROT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  trot_apply_warnings(${target})
endforeach()
