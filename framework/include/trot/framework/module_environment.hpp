#pragma once
// What a module factory may know about the robot it builds for: the merged config, the seed its
// random streams derive from, and who the robot is. The composition root fills it in.
#include <cstdint>
#include <string>

#include "trot/framework/config.hpp"

namespace trot {

struct ModuleEnvironment {
  const Config& config;
  std::uint64_t seed = 1;
  int team = 1;
  int player = 1;
  std::string behaviorsDir;
};

}  // namespace trot
