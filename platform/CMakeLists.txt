# platform: the HAL interfaces and every backend. It knows nothing of the firmware internals.
trot_library(NAME trot_platform DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS Threads::Threads)
