// trot parameters [--out FILE | --check FILE]: the documentation of every config key
// (docs/parameters.md), printed from the firmware's schema. --check fails when FILE differs, so
// a test keeps the checked-in copy current.
#include "trot/framework/parameters.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

#include "command_registry.hpp"
#include "trot/firmware/config_schema.hpp"

namespace {

// 1-based number of the first line where a and b differ.
std::size_t firstDifferentLine(const std::string& a, const std::string& b) {
  std::size_t line = 1;
  for (std::size_t i = 0; i < a.size() && i < b.size() && a[i] == b[i]; ++i) line += a[i] == '\n' ? 1 : 0;
  return line;
}

int check(const std::string& path, const std::string& generated) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << path << ": cannot read it\n";
    return 1;
  }
  std::stringstream kept;
  kept << in.rdbuf();
  if (kept.str() == generated) return 0;
  std::cerr << path << ":" << firstDifferentLine(kept.str(), generated)
            << ": differs from the parameter declarations; regenerate it with "
               "`cmake --build --preset host --target parameters_doc`\n";
  return 1;
}

int write(const std::string& path, const std::string& generated) {
  std::ofstream out(path);
  out << generated;
  if (out) return 0;
  std::cerr << "trot parameters: cannot write " << path << "\n";
  return 2;
}

void setup(CLI::App& root) {
  auto* cmd = root.add_subcommand("parameters", "print the documentation of every config key (docs/parameters.md)");
  auto out = std::make_shared<std::string>();
  auto checked = std::make_shared<std::string>();
  cmd->add_option("--out", *out, "write it to this file instead of standard output");
  cmd->add_option("--check", *checked, "exit 1 when this file differs from it")->excludes("--out");
  cmd->callback([out, checked] {
    const std::string generated = trot::param::parameterTable(trot::firmware::makeConfigSchema());
    if (!checked->empty())
      trot::tools::exitCode() = check(*checked, generated);
    else if (!out->empty())
      trot::tools::exitCode() = write(*out, generated);
    else
      std::cout << generated;
  });
}

}  // namespace

TROT_COMMAND("parameters", setup);
