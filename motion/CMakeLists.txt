# motion: kinematics, walk engine, keyframe engine and motion files, head control, odometry.
trot_library(NAME trot_motion LAYER stage DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS trot_framework Eigen3::Eigen yaml-cpp)
# Where the robot model and motion files live when no config key names them.
target_compile_definitions(trot_motion PRIVATE TROT_DEFAULT_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
