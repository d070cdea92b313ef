// trot replay LOG: runs the cognition code over a cycle log and checks every output bit for bit.
// Exit status 0: every cycle matches and the log is whole; 1: a mismatch; 2: unreadable; 3: it
// matches, but bytes of the log were not whole frames (a torn tail, a corrupt stretch).
#include "trot/firmware/replay.hpp"

#include <iostream>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "trot/build/version.hpp"

namespace {
void setup(CLI::App& root) {
  auto* cmd = root.add_subcommand("replay", "replay a cycle log through the cognition code and compare its outputs");
  auto path = std::make_shared<std::string>();
  cmd->add_option("LOG", *path, "binary cycle log (trot-firmware --log)")->required();
  cmd->callback(trot::tools::reportingErrors("trot replay", [path] {
    const auto r = trot::firmware::replayLog(*path);
    nlohmann::json j = {{"log", *path},
                        {"cycles", r.cycles},
                        {"verified", r.verified},
                        {"unverifiable", r.unverifiable},
                        {"mismatches", r.mismatches},
                        {"matches", r.matches()},
                        {"log_complete", r.logComplete},
                        {"seed", r.seed},
                        {"log_commit", r.commit},
                        {"replay_commit", trot::build::gitCommit()}};
    if (!r.logComplete) {
      j["stop_reason"] = r.stopReason;
      j["skipped_bytes"] = r.skippedBytes;
      j["resyncs"] = r.resyncs;
    }
    if (r.firstMismatchCycle >= 0) {
      j["first_mismatch_cycle"] = r.firstMismatchCycle;
      j["first_mismatch"] = r.firstMismatch;
    }
    std::cout << j.dump() << std::endl;
    // 1: an output differs; 3: what was read matches, but some of the log was not whole frames.
    trot::tools::exitCode() = !r.matches() ? 1 : r.logComplete ? 0 : 3;
  }));
}
}  // namespace

TROT_COMMAND("replay", setup);
