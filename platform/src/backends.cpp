#include "trot/hal/backends.hpp"

#include <mutex>
#include <utility>

#include "bridge/bridge_backend.hpp"
#include "null/null_backend.hpp"

namespace trot::hal {
namespace {
struct Registry {
  std::mutex mutex;
  std::vector<std::pair<std::string, BackendFactory>> factories;
};
Registry& registry() {
  static Registry r;
  return r;
}
std::unique_ptr<Backend> makeNull(const BackendOptions& options, std::string& /*error*/) {
  return std::make_unique<NullBackend>(options);
}
}  // namespace

void registerBackend(std::string_view name, BackendFactory factory) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  for (auto& [n, f] : r.factories) {
    if (n == name) {
      f = factory;
      return;
    }
  }
  r.factories.emplace_back(std::string(name), factory);
}

std::vector<std::string> backendNames() {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::vector<std::string> names{"null", "bridge"};
  for (const auto& [n, f] : r.factories)
    if (n != "null" && n != "bridge") names.push_back(n);
  return names;
}

std::unique_ptr<Backend> makeBackend(const BackendOptions& options, std::string& error) {
  if (options.kind == "null") return makeNull(options, error);
  if (options.kind == "bridge") return BridgeBackend::create(options, error);
  BackendFactory factory = nullptr;
  {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    for (const auto& [n, f] : r.factories)
      if (n == options.kind) factory = f;
  }
  if (factory != nullptr) return factory(options, error);
  std::string known;
  for (const auto& n : backendNames()) known += (known.empty() ? "" : ", ") + n;
  error = "unknown backend '" + options.kind + "' (this build has: " + known + ")";
  return nullptr;
}

}  // namespace trot::hal
