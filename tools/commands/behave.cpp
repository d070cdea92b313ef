// trot behave SCRIPT.lua --root NAME --ticks N [--world WORLD.yaml]: runs Lua behaviours against a
// scripted world, one JSON line per tick (see trot/behaviors/behave.hpp).
#include <iostream>

#include "command_registry.hpp"
#include "trot/behaviors/behave.hpp"

namespace {
void setup(CLI::App& root) {
  auto* cmd = root.add_subcommand("behave", "run Lua behaviours against a scripted world, one JSON line per tick");
  auto o = std::make_shared<trot::behaviors::BehaveOptions>();
  auto api = std::make_shared<bool>(false);
  cmd->add_option("SCRIPT", o->script, "Lua script defining behaviours and strategies");
  cmd->add_option("--root", o->root, "behaviour (runs as it is) or strategy function (chooses each cycle)");
  cmd->add_flag("--api", *api, "print the Lua API reference (behaviors/API.md) and exit");
  cmd->add_option("--ticks", o->ticks, "decision cycles to run")->check(CLI::Range(1, 10000000));
  cmd->add_option("--world", o->world, "scripted world (YAML)");
  cmd->add_option("--lib", o->libDirs, "library folder(s) for require (default: the shipped behaviors/lua)");
  cmd->add_option("--seed", o->seed, "seed of math.random");
  cmd->add_flag("--check", o->check, "assert the world file's expect list; exit 1 on a mismatch");
  cmd->callback([o, api] {
    if (*api) {
      std::cout << trot::behaviors::apiReferenceMarkdown();
      return;
    }
    if (o->script.empty() || o->root.empty()) {
      std::cerr << "trot behave: SCRIPT and --root NAME are required\n";
      trot::tools::exitCode() = 2;
      return;
    }
    trot::tools::exitCode() = trot::behaviors::runBehave(*o, std::cout);
  });
}
}  // namespace

TROT_COMMAND("behave", setup);
