#include "command_registry.hpp"

#include <exception>
#include <iostream>
#include <utility>

namespace trot::tools {

std::vector<std::pair<std::string, CommandSetup>>& commandRegistry() {
  static std::vector<std::pair<std::string, CommandSetup>> registry;
  return registry;
}

CommandRegistration::CommandRegistration(const char* name, CommandSetup setup) {
  commandRegistry().emplace_back(name, std::move(setup));
}

CLI::App& subcommandGroup(CLI::App& root, const std::string& name, const std::string& description) {
  for (CLI::App* sub : root.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == name) return *sub;
  CLI::App* group = root.add_subcommand(name, description);
  group->require_subcommand(1);
  return *group;
}

int& exitCode() {
  static int code = 0;
  return code;
}

std::function<void()> reportingErrors(std::string name, std::function<void()> body) {
  return [name = std::move(name), body = std::move(body)] {
    try {
      body();
    } catch (const std::exception& e) {
      std::cerr << name << ": " << e.what() << "\n";
      exitCode() = 2;
    }
  };
}

}  // namespace trot::tools
