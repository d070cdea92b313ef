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
