# motion: kinematics, walk engine, keyframe engine and motion files, head control, odometry.
trot_library(NAME trot_motion DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS trot_framework Eigen3::Eigen)
