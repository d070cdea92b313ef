#pragma once
#include <memory>

#include "trot/framework/module.hpp"

namespace trot::vision {
// Mean Y, U, V over a sparse grid and a checksum of every pixel: a cheap health check of the
// camera (a stuck or blank camera shows here first) and a fingerprint for log replay.
std::unique_ptr<Module> makeImageStatistics();
}  // namespace trot::vision
