// trot log show LOG: what the firmware knew, cycle by cycle. Prints the log's header and then one
// JSON line per cognition cycle with the logged representations, field by field; --only and
// --from/--to narrow it down.
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "command_registry.hpp"
#include "trot/firmware/cognition.hpp"
#include "trot/firmware/cycle_log.hpp"
#include "trot/firmware/log_channels.hpp"

namespace {
using trot::firmware::LogChannel;

struct ShowOptions {
  std::string path;
  std::vector<std::string> only;
  long long from = 0;
  long long to = -1;  // -1: to the end
  bool withConfig = false;
};

std::string knownNames() {
  std::string names;
  for (const LogChannel& c : trot::firmware::logChannels()) names += (names.empty() ? "" : ", ") + std::string(c.name);
  return names;
}

// --only NAME[,NAME...] (repeatable) as a set, each name checked against the channels.
std::set<std::string> wantedNames(const std::vector<std::string>& only) {
  std::set<std::string> wanted;
  for (const std::string& item : only) {
    std::stringstream list(item);
    std::string name;
    while (std::getline(list, name, ',')) {
      if (name.empty()) continue;
      if (trot::firmware::findLogChannel(name) == nullptr)
        throw std::runtime_error("--only " + name +
                                 ": no such representation in the log format (known: " + knownNames() + ")");
      wanted.insert(name);
    }
  }
  return wanted;
}

nlohmann::json headerJson(const trot::firmware::LogHeader& h, bool withConfig) {
  nlohmann::json j = {{"format_version", h.version}, {"seed", h.seed},       {"team", h.team},
                      {"player", h.player},          {"backend", h.backend}, {"commit", h.commit}};
  if (withConfig) j["config"] = h.config;
  return {{"header", j}};
}

nlohmann::json cycleJson(const trot::firmware::DecodedCycle& cycle, const std::set<std::string>& wanted) {
  nlohmann::json line = {{"cycle", cycle.cycle}};
  for (const auto& section : cycle.sections) {
    const std::string name(section.name);
    if (!wanted.empty() && !wanted.contains(name)) continue;
    const LogChannel* channel = trot::firmware::findLogChannel(name);
    if (channel == nullptr) {
      line[name] = {{"unknown_bytes", section.size}};
      continue;
    }
    trot::ByteReader in(section.data, section.size);
    line[name] = nlohmann::json::parse(channel->json(in));
  }
  return line;
}

int show(const ShowOptions& options) {
  const std::set<std::string> wanted = wantedNames(options.only);
  const auto log = trot::firmware::readCycleLog(options.path);
  std::cout << headerJson(trot::firmware::logHeaderOf(log, options.path), options.withConfig).dump() << "\n";
  trot::firmware::DecodedCycle cycle;
  for (const auto& frame : log.frames) {
    if (frame.kind != trot::firmware::FrameKind::Cognition) continue;
    if (!trot::firmware::decodeCycle(frame.payload, frame.size, cycle))
      throw std::runtime_error(options.path + ": undecodable cognition frame at byte " + std::to_string(frame.offset));
    const auto number = static_cast<long long>(cycle.cycle);
    if (number < options.from || (options.to >= 0 && number > options.to)) continue;
    std::cout << cycleJson(cycle, wanted).dump() << "\n";
  }
  if (!log.complete) std::cerr << "trot log show: " << options.path << ": " << log.stopReason << "\n";
  return 0;
}

void setup(CLI::App& root) {
  auto& group = trot::tools::subcommandGroup(root, "log", "read cycle logs (trot-firmware --log)");
  auto* cmd = group.add_subcommand("show", "print a cycle log's representations, one JSON line per cycle");
  auto options = std::make_shared<ShowOptions>();
  cmd->add_option("LOG", options->path, "binary cycle log")->required();
  cmd->add_option("--only", options->only,
                  "representations to print (comma list or repeated), e.g. GameState,RobotPose");
  cmd->add_option("--from", options->from, "first cycle to print")->check(CLI::NonNegativeNumber);
  cmd->add_option("--to", options->to, "last cycle to print (default: the last)");
  cmd->add_flag("--config", options->withConfig, "include the effective configuration in the header line");
  cmd->callback(trot::tools::reportingErrors("trot log show", [options] { trot::tools::exitCode() = show(*options); }));
}
}  // namespace

TROT_COMMAND("log", setup);
