// trot-firmware: what runs on the robot (and, unchanged, against the simulator).
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "trot/build/version.hpp"
#include "trot/firmware/config_schema.hpp"
#include "trot/firmware/runtime.hpp"
#include "trot/firmware/view_hook.hpp"
#include "trot/hal/backends.hpp"

namespace {
std::atomic<bool> gStop{false};
void onSignal(int /*signal*/) { gStop = true; }

// Lockstep with a live view: one cognition cycle at a time, so that the page can pause, step and
// pace the run and read the simulator between cycles. A signal handler cannot wake the view, so a
// watcher does when one arrives.
void runLockstepWithView(trot::firmware::Runtime& runtime, trot::firmware::ViewService& view, std::uint64_t cycles) {
  std::atomic<bool> done{false};
  std::thread watcher([&] {
    while (!gStop && !done) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    view.release();
  });
  while (!gStop && (cycles == 0 || runtime.cognitionCycles() < cycles) &&
         runtime.runLockstep(runtime.cognitionCycles() + 1))
    view.cycleDone();
  done = true;
  watcher.join();
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trot-firmware: the Trot robot firmware (cognition and motion loops over a HAL)"};
  app.set_version_flag(
      "--version", std::string("trot-firmware ") + trot::build::version() + " (git " + trot::build::gitCommit() + ")");
  trot::hal::BackendOptions backendOptions;
  bool printStats = false;
  bool dumpConfig = false;
  std::uint64_t cycles = 0;
  std::string logPath;
  std::string humanLog;
  std::string robotConfig;
  std::string scenario;
  std::vector<std::string> overrides;
  std::string behaviorsDir;
  std::string viewAddress;
  app.add_option("--backend", backendOptions.kind, "HAL backend")->check(CLI::IsMember(trot::hal::backendNames()));
  app.add_flag("--lockstep", backendOptions.lockstep, "let the backend own time (deterministic)");
  app.add_option("--seed", backendOptions.seed, "seed of every random generator");
  app.add_option("--cycles", cycles, "stop after this many cognition cycles (0: run until a signal)");
  app.add_option("--log", logPath, "write the binary cycle log here");
  app.add_option("--human-log", humanLog, "also write the human log to this file");
  app.add_flag("--stats", printStats, "print cycle statistics as JSON at exit");
  app.add_option("--robot-config", robotConfig, "robot config layer (YAML)")->check(CLI::ExistingFile);
  app.add_option("--scenario", scenario, "scenario config layer (YAML)")->check(CLI::ExistingFile);
  app.add_option("--set", overrides, "override a config key: key=value (repeatable)");
  app.add_flag("--dump-config", dumpConfig, "print the effective configuration and exit");
  app.add_option("--connect", backendOptions.connect,
                 "bridge: the hardware daemon's address (unix:PATH, tcp:HOST:PORT)");
  app.add_option("--connect-timeout-ms", backendOptions.connectTimeoutMs, "bridge: how long to retry connecting")
      ->check(CLI::Range(0, 600000));
  app.add_option("--silence-timeout-ms", backendOptions.silenceTimeoutMs, "bridge: a daemon silent this long is gone")
      ->check(CLI::Range(10, 600000));
  // The GameController and its TeamCommunicationMonitor know teams 1-100 only.
  app.add_option("--team", backendOptions.team, "team number, 1-100 (the GameController's range)")
      ->check(CLI::Range(1, 100));
  app.add_option("--player", backendOptions.player, "player number")->check(CLI::Range(1, 20));
  app.add_option("--behaviors", behaviorsDir, "folder of Lua behaviours");
  bool degraded = false;
  app.add_flag("--degraded", degraded,
               "start even without a colour table or motions (vision.allow_no_color_table, motion.allow_no_motions); "
               "--stats lists what is missing under degraded");
  app.add_option("--view", viewAddress, "serve the live view of this robot on HOST:PORT (host builds)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a bad command line is a configuration error (status 2).
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  }

  std::vector<spdlog::sink_ptr> sinks{std::make_shared<spdlog::sinks::stderr_color_sink_mt>()};
  if (!humanLog.empty()) sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(humanLog, true));
  auto logger = std::make_shared<spdlog::logger>("trot", sinks.begin(), sinks.end());
  logger->flush_on(spdlog::level::info);  // a test or an operator tailing the log sees events as they happen
  spdlog::set_default_logger(logger);

  const trot::ConfigSchema schema = trot::firmware::makeConfigSchema();
  trot::Config config(schema);
  try {
    if (degraded) {
      config.applyOverride("vision.allow_no_color_table=true");
      config.applyOverride("motion.allow_no_motions=true");
    }
    if (!robotConfig.empty()) config.applyFile(robotConfig);
    if (!scenario.empty()) config.applyFile(scenario);
    for (const auto& o : overrides) config.applyOverride(o);
  } catch (const trot::ConfigError& e) {
    std::cerr << "trot-firmware: configuration error: " << e.what() << "\n";
    return 2;
  }
  if (dumpConfig) {
    std::cout << config.dump();
    return 0;
  }
  spdlog::set_level(spdlog::level::from_str(config.getString("log.level")));
  backendOptions.motionPeriod = config.getInt("motion.period_ms") * trot::hal::kNsPerMs;
  backendOptions.cameraPeriod = config.getInt("cognition.period_ms") * trot::hal::kNsPerMs;
  backendOptions.bindAddress = config.getString("network.bind_address");
  backendOptions.sendAddress = config.getString("network.team_address");

  std::string error;
  auto backend = trot::hal::makeBackend(backendOptions, error);
  if (!backend) {
    std::cerr << "trot-firmware: " << error << "\n";
    return 2;
  }
  // A bridge daemon decides where this robot's ports are (several robots share one host).
  const trot::hal::NetworkSettings network = backend->networkSettings();
  if (!network.bindAddress.empty()) config.applyOverride("network.bind_address=" + network.bindAddress);
  if (!network.sendAddress.empty()) config.applyOverride("network.team_address=" + network.sendAddress);
  if (network.gameControllerPort != 0)
    config.applyOverride("network.gamecontroller_port=" + std::to_string(network.gameControllerPort));
  if (network.returnPort != 0) config.applyOverride("network.return_port=" + std::to_string(network.returnPort));
  if (network.teamPortBase != 0) config.applyOverride("network.team_port_base=" + std::to_string(network.teamPortBase));
  trot::firmware::RuntimeOptions options;
  options.seed = backendOptions.seed;
  options.team = backendOptions.team;
  options.player = backendOptions.player;
  options.logPath = logPath;
  options.behaviorsDir = behaviorsDir;
  options.configDump = config.dump();

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  try {
    trot::firmware::Runtime runtime(config, *backend, options);
    std::unique_ptr<trot::firmware::ViewService> view;
    if (!viewAddress.empty()) {
      const auto factory = trot::firmware::viewFactory();
      if (factory == nullptr) {
        std::cerr << "trot-firmware: --view: this build has no view\n";
        return 2;
      }
      view = factory({runtime, *backend, config, options.team, options.player, viewAddress}, error);
      if (!view) {
        std::cerr << "trot-firmware: " << error << "\n";
        return 2;
      }
      std::cerr << "trot-firmware: view on " << view->url() << std::endl;
    }
    spdlog::info("trot-firmware {} (git {}) backend={} lockstep={} seed={}", trot::build::version(),
                 trot::build::gitCommit(), backend->name(), backend->ownsTime(), options.seed);
    nlohmann::json realtime;
    if (backend->ownsTime() && view) {
      runLockstepWithView(runtime, *view, cycles);
    } else if (backend->ownsTime()) {
      if (cycles == 0) {
        while (!gStop && runtime.runLockstep(runtime.cognitionCycles() + 25)) {
        }
      } else {
        runtime.runLockstep(cycles);
      }
    } else {
      const auto report = runtime.runRealtime(cycles, gStop);
      realtime = {{"sched_fifo", report.schedFifo},
                  {"sched_fifo_error", report.schedFifoError},
                  {"memory_locked", report.memoryLocked},
                  {"memory_lock_error", report.memoryLockError}};
    }
    runtime.writeStatsToLog();
    const std::string failure = backend->failure();
    if (printStats) {
      auto stats = runtime.statsJson();
      if (!realtime.is_null()) stats["realtime"] = realtime;
      stats["backend_failure"] = failure;
      std::cout << stats.dump(2) << std::endl;
    }
    if (!failure.empty()) {
      std::cerr << "trot-firmware: " << failure << "\n";
      return 3;
    }
  } catch (const std::exception& e) {
    std::cerr << "trot-firmware: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
