// The behave runner as a small test executable, so the Lua behaviour tests need only
// trot_behaviors (the same code as `trot behave`, see tools/commands/behave.cpp).
#include <iostream>

#include <CLI/CLI.hpp>

#include "trot/behaviors/behave.hpp"

int main(int argc, char** argv) {
  CLI::App app("run Lua behaviours against a scripted world");
  trot::behaviors::BehaveOptions o;
  bool api = false;
  app.add_option("SCRIPT", o.script);
  app.add_option("--root", o.root);
  app.add_flag("--api", api);
  app.add_option("--ticks", o.ticks);
  app.add_option("--world", o.world);
  app.add_option("--lib", o.libDirs);
  app.add_option("--seed", o.seed);
  app.add_flag("--check", o.check);
  CLI11_PARSE(app, argc, argv);
  // The scripted world has no clock of its own and the tests share a host with others: the
  // wall-clock backstops would make a result depend on the host's load. The instruction budget
  // still bounds every tick; the engine's unit tests cover the wall-clock aborts.
  o.limits.tickWallUs = 10'000'000;
  o.limits.loadWallUs = 60'000'000;
  if (api) {
    std::cout << trot::behaviors::apiReferenceMarkdown();
    return 0;
  }
  if (o.script.empty() || o.root.empty()) {
    std::cerr << "SCRIPT and --root NAME are required\n";
    return 2;
  }
  return trot::behaviors::runBehave(o, std::cout);
}
