#include "command_registry.hpp"

namespace trot::tools {

std::vector<std::pair<std::string, CommandSetup>>& commandRegistry() {
  static std::vector<std::pair<std::string, CommandSetup>> registry;
  return registry;
}

CommandRegistration::CommandRegistration(const char* name, CommandSetup setup) {
  commandRegistry().emplace_back(name, std::move(setup));
}

int& exitCode() {
  static int code = 0;
  return code;
}

}  // namespace trot::tools
