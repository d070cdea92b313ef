#pragma once

namespace trot::sim {
// Registers the simulator's HAL backends ("sim") with trot::hal::makeBackend. Host builds only.
void registerBackends();
}  // namespace trot::sim
