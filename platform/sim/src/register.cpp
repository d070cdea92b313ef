#include "trot/sim/register.hpp"

#include "minimal_sim_backend.hpp"
#include "trot/hal/backends.hpp"

namespace trot::sim {

void registerBackends() {
  hal::registerBackend("sim", [](const hal::BackendOptions& options, std::string& /*error*/) -> std::unique_ptr<hal::Backend> {
    return std::make_unique<hal::MinimalSimBackend>(options);
  });
}

}  // namespace trot::sim
