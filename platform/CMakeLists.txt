# platform: the HAL interfaces, shared utilities (seeded RNG, CRC), the wire protocols, and the
# null and bridge backends (with the bridge's daemon side and the UDP network). The ground every
# other library stands on; it includes nothing of the project's above it.
trot_library(NAME trot_hal LAYER platform DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPS Threads::Threads spdlog::spdlog fmt::fmt)
