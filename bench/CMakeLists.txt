# bench: Google Benchmarks, one executable per area (bench/<area>/*.cpp -> trot_bench_<area>).
file(GLOB areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area_dir ${areas})
  if(IS_DIRECTORY ${area_dir})
    get_filename_component(area ${area_dir} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${area_dir}/*.cpp)
    if(sources)
      add_executable(trot_bench_${area} ${sources})
      target_link_libraries(trot_bench_${area} PRIVATE trot_firmware trot_vision trot_worldmodel trot_motion trot_behaviors
        trot_hal trot_sim trot_experiments benchmark::benchmark ${OpenCV_LIBS})
      target_compile_definitions(trot_bench_${area} PRIVATE TROT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                 TROT_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
      trot_apply_warnings(trot_bench_${area})
    endif()
  endif()
endforeach()
# The match benchmark times the `trot` executable itself.
if(TARGET trot_bench_match AND TARGET trot)
  add_dependencies(trot_bench_match trot)
endif()
