#pragma once
#include <memory>
#include <string>

#include "trot/hal/hal.hpp"

namespace trot::hal {

// Creates the backend named in options.kind. Returns nullptr and fills error when the kind is
// unknown or the backend cannot start (e.g. a bridge that cannot connect).
std::unique_ptr<Backend> makeBackend(const BackendOptions& options, std::string& error);

}  // namespace trot::hal
