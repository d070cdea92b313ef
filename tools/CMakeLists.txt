# tools: what only host programs and tests use.
# trot_experiments: the ball-tracking experiment and its CSV format (also in robot builds, for the
# world model's unit tests; the firmware never links it).
trot_library(NAME trot_experiments LAYER tools DIR ${CMAKE_CURRENT_SOURCE_DIR}/experiments DEPS trot_worldmodel)

# trot_series: runs a list of independent command lines on a local process pool or as one Slurm
# job array (host only: the robot never runs a series).
if(TROT_HOST_TOOLS)
  trot_library(NAME trot_series LAYER tools DIR ${CMAKE_CURRENT_SOURCE_DIR}/series)
  # trot_evaluation: what a match measures (metrics per team, the recorder that watches the World
  # and the Referee), series of matches summed up, the teams that play them, and their pictures.
  trot_library(NAME trot_evaluation LAYER tools DIR ${CMAKE_CURRENT_SOURCE_DIR}/evaluation
               DEPS trot_sim nlohmann_json::nlohmann_json PRIVATE_DEPS ${OpenCV_LIBS} yaml-cpp)
  # rev:REV teams come out of this repository (git archive).
  target_compile_definitions(trot_evaluation PRIVATE TROT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # trot_view: the live view and the replay of a match in the browser (web server, the snapshots'
  # JSON, the controls); the page itself is plain files in view/web, installed beside the CLI.
  trot_library(NAME trot_view LAYER tools DIR ${CMAKE_CURRENT_SOURCE_DIR}/view
               DEPS trot_firmware trot_vision nlohmann_json::nlohmann_json PRIVATE_DEPS PkgConfig::HTTPLIB)
  target_compile_definitions(trot_view PRIVATE TROT_VIEW_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/view/web"
                             TROT_VIEW_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/share/trot/view")
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/view/web/ DESTINATION share/trot/view)
  # trot-firmware --view: an object file (kept by the linker) that registers the view's factory.
  add_library(trot_view_firmware OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/view/registration/firmware_view.cpp)
  target_link_libraries(trot_view_firmware PUBLIC trot_view trot_sim)
  trot_apply_warnings(trot_view_firmware)
  target_link_libraries(trot-firmware PRIVATE trot_view_firmware)
endif()

if(TROT_HOST_TOOLS)
  # The host CLI `trot`, one program with subcommands. Each file in commands/ registers its
  # subcommand itself (TROT_COMMAND), so adding a command touches no shared file.
  file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
  add_executable(trot main.cpp command_registry.cpp ${command_sources})
  target_include_directories(trot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(trot PRIVATE trot_firmware trot_hal trot_sim trot_vision trot_worldmodel
    trot_motion trot_behaviors trot_audio trot_experiments trot_evaluation trot_series trot_view trot_build_info CLI11::CLI11
    nlohmann_json::nlohmann_json
    ${OpenCV_LIBS} box2d::box2d)
  trot_apply_warnings(trot)

  # docs/parameters.md is printed from the parameter declarations; this target rewrites it (ctest
  # docs.parameters fails while the checked-in copy differs).
  add_custom_target(parameters_doc COMMAND trot parameters --out ${CMAKE_SOURCE_DIR}/docs/parameters.md
    COMMENT "Writing docs/parameters.md" VERBATIM)
endif()
