// Linked as an object file into the host executables (trot-firmware, trot): the "sim" backend is
// registered before main() runs, so the composition root never names the simulator.
#include "trot/sim/register.hpp"

namespace {
const bool kSimBackendRegistered = (trot::sim::registerBackends(), true);
}  // namespace
