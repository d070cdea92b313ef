# sim: the simulator (world, renderer, referee and its GameController) and its "sim" HAL backend.
# Host builds only. Robot kinematics and ball effects come from trot_motion (one robot model, one
# effect table); it knows nothing of the firmware's internals.
trot_library(NAME trot_sim LAYER sim DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS trot_hal trot_framework trot_motion box2d::box2d)
# The renderer's per-row loops are written to be vectorised. GCC's -O2 cost model vectorises
# only loops whose trip count is a known multiple of the vector width, hence -O3; and a float
# comparison may trap unless told otherwise, which keeps min/select out of vector code. The
# renderer uses no floating-point exceptions.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/renderer.cpp
  PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>;-fno-trapping-math")

# An object file (not an archive member, which the linker would drop) whose static initialiser
# registers the "sim" backend: an executable that links it knows the backend before main().
add_library(trot_sim_backend OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/registration/self_register.cpp)
target_link_libraries(trot_sim_backend PUBLIC trot_sim)
trot_apply_warnings(trot_sim_backend)
target_link_libraries(trot-firmware PRIVATE trot_sim_backend)
