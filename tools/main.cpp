// trot: the host CLI. Subcommands live in commands/, one file each.
#include <algorithm>
#include <iostream>

#include "command_registry.hpp"
#include "trot/build/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"trot: host tools for the Trot robot-soccer firmware (simulator, vision, replay, deploy)"};
  app.set_version_flag("--version", std::string("trot ") + trot::build::version() + " (git " +
                                        trot::build::gitCommit() + ")");
  app.require_subcommand(1);
  auto& registry = trot::tools::commandRegistry();
  std::sort(registry.begin(), registry.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [name, setup] : registry) setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "trot: " << e.what() << "\n";
    return 1;
  }
  return trot::tools::exitCode();
}
