#include "trot/sim/register.hpp"

#include "trot/hal/backends.hpp"
#include "trot/sim/sim_backend.hpp"

namespace trot::sim {

void registerBackends() {
  hal::registerBackend("sim", [](const hal::BackendOptions& options, std::string& error) -> std::unique_ptr<hal::Backend> {
    try {
      return std::make_unique<SimBackend>(options, loadField(defaultFieldPath()));
    } catch (const std::exception& e) {
      error = std::string("sim backend: ") + e.what();
      return nullptr;
    }
  });
}

}  // namespace trot::sim
