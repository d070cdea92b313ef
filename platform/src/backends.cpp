#include "trot/hal/backends.hpp"

#include "null/null_backend.hpp"
#include "sim/minimal_sim_backend.hpp"

namespace trot::hal {

std::unique_ptr<Backend> makeBackend(const BackendOptions& options, std::string& error) {
  if (options.kind == "null") return std::make_unique<NullBackend>(options);
  if (options.kind == "sim") return std::make_unique<MinimalSimBackend>(options);
  error = "unknown backend '" + options.kind + "' (allowed: sim, null, bridge)";
  return nullptr;
}

}  // namespace trot::hal
