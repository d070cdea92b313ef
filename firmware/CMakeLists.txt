# firmware: the composition root. The runtime (loops, cycle log, replay), the GameController
# client, the health monitor, the module list and the trot-firmware executable.
trot_library(NAME trot_firmware LAYER root DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS trot_framework trot_hal trot_vision trot_audio trot_worldmodel trot_motion trot_behaviors Eigen3::Eigen spdlog::spdlog
       fmt::fmt nlohmann_json::nlohmann_json trot_build_info)

add_executable(trot-firmware app/main.cpp)
target_link_libraries(trot-firmware PRIVATE trot_firmware trot_build_info CLI11::CLI11)
trot_apply_warnings(trot-firmware)
install(TARGETS trot-firmware RUNTIME DESTINATION bin)
# Host builds: sim/CMakeLists.txt links the simulator's backend into trot-firmware, where it
# registers itself by name; the robot build has none of it.
