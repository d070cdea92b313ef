// trot sim-daemon: a robot's hardware daemon, simulated. It serves one robot's simulated body
// (a standalone sim backend: its own world with the robot and a ball) over the bridge protocol
// to whatever firmware connects, and takes the next connection when that firmware leaves or
// restarts, as the servo/camera daemon on a robot does. Deploy tests run the deployed firmware
// against it ("sim-bridge mode").
#include <chrono>
#include <csignal>
#include <thread>
#include <iostream>
#include <memory>

#include <spdlog/spdlog.h>

#include "command_registry.hpp"
#include "trot/framework/field_model.hpp"
#include "trot/hal/bridge_server.hpp"
#include "trot/sim/sim_backend.hpp"

namespace {
using namespace trot;

std::atomic<bool> gStop{false};
void onSignal(int /*signal*/) { gStop = true; }

struct DaemonOptions {
  std::string listen = "unix:/tmp/trot-sim-daemon.sock";
  std::uint64_t seed = 1;
  int replyTimeoutMs = 5000;
  int sessions = 0;  // stop after this many firmware sessions (0: until a signal)
  bool fast = false;  // step as fast as the firmware answers instead of every 5 ms of wall time
};

int runDaemon(const DaemonOptions& o) {
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  const FieldModel field = loadField(defaultFieldPath());
  hal::bridge::ServerOptions serverOptions;
  serverOptions.replyTimeoutMs = o.replyTimeoutMs;
  serverOptions.admitTimeoutMs = 500;  // short, so a signal is noticed while nobody connects
  hal::bridge::Server server(serverOptions);
  std::string error;
  if (!server.listen(o.listen, error)) {
    std::cerr << "trot sim-daemon: " << error << "\n";
    return 2;
  }
  std::cerr << "trot sim-daemon: serving a simulated robot on " << o.listen << std::endl;
  int sessions = 0;
  std::vector<hal::bridge::Departure> departures;
  while (!gStop && (o.sessions == 0 || sessions < o.sessions)) {
    server.forgetDeparted();
    error.clear();
    const bool admitted = server.admit(
        1,
        [](const protocol::bridge::Hello& hello, std::string& name, std::string& /*reason*/) {
          name = "team " + std::to_string(hello.team) + " player " + std::to_string(hello.player);
          return 0;
        },
        [](int) { return protocol::bridge::NetworkPlan{}; }, error);
    if (!admitted) continue;  // nobody yet: look at the stop flag, then wait again
    ++sessions;
    // A fresh body for every session: a restarted firmware starts on a standing robot.
    hal::BackendOptions b;
    b.lockstep = true;
    b.seed = o.seed + static_cast<std::uint64_t>(sessions);
    sim::SimBackend robot(b, field);
    server.attach(0, robot);
    std::uint64_t steps = 0;
    auto next = std::chrono::steady_clock::now();
    while (!gStop && server.connected() > 0) {
      if (!o.fast) {
        // Like the robot's servo board: one sensor frame every motion period of wall time.
        next += std::chrono::nanoseconds(b.motionPeriod);
        std::this_thread::sleep_until(next);
      }
      robot.advance();
      server.sendStep();
      server.collectReplies(departures);
      ++steps;
    }
    for (const auto& d : departures) std::cerr << "trot sim-daemon: " << d.name << " " << d.reason << " after " << steps << " steps\n";
    departures.clear();
  }
  server.finish(protocol::bridge::ByeReason::Shutdown, "sim-daemon stopped");
  return 0;
}

void setup(CLI::App& root) {
  auto* cmd = root.add_subcommand("sim-daemon", "serve a simulated robot body over the bridge, as a robot's hardware daemon does");
  auto o = std::make_shared<DaemonOptions>();
  cmd->add_option("--listen", o->listen, "bridge address (unix:PATH or tcp:127.0.0.1:PORT)");
  cmd->add_option("--seed", o->seed, "seed of the simulated body");
  cmd->add_option("--bridge-timeout-ms", o->replyTimeoutMs, "a firmware silent this long is dropped")->check(CLI::Range(10, 600000));
  cmd->add_option("--sessions", o->sessions, "stop after this many firmware sessions (0: until SIGTERM)")->check(CLI::Range(0, 1000000));
  cmd->add_flag("--fast", o->fast, "do not pace to the wall clock (step as soon as the firmware answers)");
  cmd->callback([o] { trot::tools::exitCode() = runDaemon(*o); });
}
}  // namespace

TROT_COMMAND("sim-daemon", setup);
