#pragma once
// Builds a lockstep firmware over a chosen backend for tests.
#include <filesystem>
#include <memory>
#include <string>

#include "trot/firmware/config_schema.hpp"
#include "trot/firmware/runtime.hpp"
#include "trot/hal/backends.hpp"
#include "trot/sim/register.hpp"

namespace trot::testing {

struct LockstepFirmware {
  ConfigSchema schema = firmware::makeConfigSchema();
  Config config{schema};
  std::unique_ptr<hal::Backend> backend;
  std::unique_ptr<firmware::Runtime> runtime;

  explicit LockstepFirmware(const std::string& kind = "null", std::uint64_t seed = 1, std::string logPath = "") {
    sim::registerBackends();
    hal::BackendOptions options;
    options.kind = kind;
    options.lockstep = true;
    options.seed = seed;
    std::string error;
    backend = hal::makeBackend(options, error);
    if (!backend) throw std::runtime_error(error);
    firmware::RuntimeOptions runtimeOptions;
    runtimeOptions.seed = seed;
    runtimeOptions.logPath = std::move(logPath);
    runtimeOptions.configDump = config.dump();
    runtime = std::make_unique<firmware::Runtime>(config, *backend, runtimeOptions);
  }
};

inline std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("trot_test_" + std::to_string(::getpid()) + "_" + name)).string();
}

}  // namespace trot::testing
