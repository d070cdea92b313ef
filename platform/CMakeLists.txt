# platform: the HAL and its backends, in two targets.
#   trot_hal: the HAL interfaces, shared utilities (seeded RNG, CRC), the null and bridge
#             backends, the bridge daemon side and the network; it is all the robot build needs.
#   trot_sim: the simulator and its backend (host builds only); robot kinematics and ball effects
#             from trot_motion (one robot model, one effect table). It knows nothing of the
#             firmware internals.
trot_library(NAME trot_hal DIR ${CMAKE_CURRENT_SOURCE_DIR}/hal DEPS Threads::Threads spdlog::spdlog fmt::fmt)
if(TROT_HOST_TOOLS)
  trot_library(NAME trot_sim DIR ${CMAKE_CURRENT_SOURCE_DIR}/sim DEPS trot_hal trot_framework trot_motion box2d::box2d)
endif()
if(TROT_HOST_TOOLS)
  # The renderer's per-row loops are written to be vectorised. GCC's -O2 cost model vectorises
  # only loops whose trip count is a known multiple of the vector width, hence -O3; and a float
  # comparison may trap unless told otherwise, which keeps min/select out of vector code. The
  # renderer uses no floating-point exceptions.
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/sim/src/renderer.cpp TARGET_DIRECTORY trot_sim
                              PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>;-fno-trapping-math")
endif()
