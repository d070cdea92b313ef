#pragma once
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "trot/hal/hal.hpp"

namespace trot::hal {

using BackendFactory = std::unique_ptr<Backend> (*)(const BackendOptions& options, std::string& error);

// Backends register by name at start-up: "null" is always there; the simulator registers
// "sim" on host builds (trot::sim::registerBackends), the bridge registers "bridge".
void registerBackend(std::string_view name, BackendFactory factory);
std::vector<std::string> backendNames();

// Creates the backend named in options.kind. Returns nullptr and fills error when the kind is
// unknown or the backend cannot start (e.g. a bridge that cannot connect).
std::unique_ptr<Backend> makeBackend(const BackendOptions& options, std::string& error);

}  // namespace trot::hal
