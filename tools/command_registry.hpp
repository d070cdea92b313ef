#pragma once
// Subcommands of `trot` register themselves: each commands/NAME.cpp has one TROT_COMMAND that
// adds its CLI11 subcommand. The files are compiled into the executable (not a library) so their
// registrations are never dropped by the linker.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace trot::tools {

using CommandSetup = std::function<void(CLI::App& root)>;

struct CommandRegistration {
  CommandRegistration(const char* name, CommandSetup setup);
};

std::vector<std::pair<std::string, CommandSetup>>& commandRegistry();

// A subcommand shared by several files (e.g. `trot experiment`, `trot colortable`): the first
// caller creates it, later callers get the same one and add their own subcommands to it.
CLI::App& subcommandGroup(CLI::App& root, const std::string& name, const std::string& description);

// Set by a subcommand's callback: the process exit code.
int& exitCode();

// A subcommand's callback that runs `body`; an exception from it is printed as "NAME: what" on
// stderr and makes the exit code 2, so bad input ends in a clear message, not an abort.
std::function<void()> reportingErrors(std::string name, std::function<void()> body);

}  // namespace trot::tools

#define TROT_COMMAND_CONCAT2(a, b) a##b
#define TROT_COMMAND_CONCAT(a, b) TROT_COMMAND_CONCAT2(a, b)
#define TROT_COMMAND(name, setup) \
  static const ::trot::tools::CommandRegistration TROT_COMMAND_CONCAT(trotCommand_, __LINE__)(name, setup)
