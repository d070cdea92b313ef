# vision: camera model, colour table, segmentation, object recognition, colour-table learning.
trot_library(NAME trot_vision LAYER stage DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS trot_framework Eigen3::Eigen PRIVATE_DEPS spdlog::spdlog fmt::fmt)
