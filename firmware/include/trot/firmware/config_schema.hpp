#pragma once
#include "trot/framework/config.hpp"

namespace trot::firmware {
// Every configuration key the firmware knows, with its default, range and meaning.
ConfigSchema makeConfigSchema();
}  // namespace trot::firmware
