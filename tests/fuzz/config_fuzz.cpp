// Fuzzes the layered config loader with arbitrary YAML: it may refuse, never crash.
#include <string>

#include "trot/firmware/config_schema.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const trot::ConfigSchema schema = trot::firmware::makeConfigSchema();
  trot::Config config(schema);
  try {
    config.applyYaml(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const trot::ConfigError&) {
  }
  return 0;
}
