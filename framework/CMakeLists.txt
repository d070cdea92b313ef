# framework: module declarations, blackboard, pipeline, representations, config and its schema,
# serialisation, the field model and kick-off plans. Every pipeline stage builds on it.
trot_library(NAME trot_framework LAYER framework DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS trot_hal yaml-cpp)
# Data files (fields, robots, motions, colour tables) are found in $TROT_DATA_DIR, then the
# installed share folder, then the source tree.
target_compile_definitions(trot_framework PRIVATE
  TROT_SOURCE_DATA_DIR="${CMAKE_SOURCE_DIR}/data" TROT_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/trot/data")
