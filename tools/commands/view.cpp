// trot view DIR: a finished `trot match` in the live view's page, from its output folder, with a
// time slider. Serves until interrupted (or for --for seconds).
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

#include "command_registry.hpp"
#include "trot/framework/field_model.hpp"
#include "trot/view/replay_source.hpp"
#include "trot/view/server.hpp"

namespace {

struct ViewOptions {
  std::string folder;
  std::string address = "127.0.0.1:8080";
  double forSeconds = 0.0;
};

std::atomic<bool> gStop{false};
void onSignal(int /*signal*/) { gStop = true; }

int runView(const ViewOptions& o) {
  const trot::FieldModel field = trot::loadField(trot::defaultFieldPath());
  trot::view::ReplaySource source(o.folder, field);
  trot::view::ViewServer server(source);
  std::string error;
  if (!server.start(o.address, error)) {
    std::cerr << "trot view: " << error << "\n";
    return 2;
  }
  std::cerr << "trot view: " << source.samples().size() << " samples, " << source.duration() << " s of " << o.folder
            << " on " << server.url() << std::endl;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.forSeconds);
  while (!gStop && (o.forSeconds <= 0.0 || std::chrono::steady_clock::now() < end))
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  return 0;
}

void setup(CLI::App& root) {
  auto* cmd = root.add_subcommand("view", "replay a finished match (a `trot match` output folder) in the browser");
  auto o = std::make_shared<ViewOptions>();
  cmd->add_option("folder", o->folder, "the match's output folder (track.csv, localization.csv, summary.json)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--view", o->address, "serve on HOST:PORT (port 0: any free one, printed on stderr)");
  cmd->add_option("--for", o->forSeconds, "stop after this many seconds (default: until interrupted)")
      ->check(CLI::Range(0.0, 1e7));
  cmd->callback(trot::tools::reportingErrors("trot view", [o] { trot::tools::exitCode() = runView(*o); }));
}
}  // namespace

TROT_COMMAND("view", setup);
