# firmware: two layers. trot_framework is the narrow base every module library builds on (module
# declarations, blackboard, representations, config); trot_firmware is the runtime itself
# (loops, world model, GameController, logging, replay) and the trot-firmware executable.
trot_library(NAME trot_framework DIR ${CMAKE_CURRENT_SOURCE_DIR}/framework
  DEPS trot_hal yaml-cpp)
# Data files (fields, robots, motions, colour tables) are found in $TROT_DATA_DIR, then the
# installed share folder, then the source tree.
target_compile_definitions(trot_framework PRIVATE
  TROT_SOURCE_DATA_DIR="${CMAKE_SOURCE_DIR}/data" TROT_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/trot/data")

trot_library(NAME trot_firmware DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS trot_framework trot_hal trot_vision trot_motion trot_behaviors Eigen3::Eigen spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json trot_build_info)

add_executable(trot-firmware app/main.cpp)
target_link_libraries(trot-firmware PRIVATE trot_firmware trot_build_info)
trot_apply_warnings(trot-firmware)
target_link_libraries(trot-firmware PRIVATE CLI11::CLI11)
if(TROT_HOST_TOOLS)
  # The one place the host build differs: the simulator registers its backend.
  target_link_libraries(trot-firmware PRIVATE trot_sim)
  target_compile_definitions(trot-firmware PRIVATE TROT_WITH_SIM=1)
endif()
install(TARGETS trot-firmware RUNTIME DESTINATION bin)

# The particle weighting loops are written for the vectoriser: -fopenmp-simd honours their
# `omp simd` (no OpenMP runtime), and without errno and trapping-math their sqrt and selects need
# no branches. No value changes with them except the fit's sum, which the vector loop adds in a
# different order.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/worldmodel/particle_weighting.cpp
  PROPERTIES COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno;-fno-trapping-math")
