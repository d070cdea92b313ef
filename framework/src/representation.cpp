#include "trot/framework/representation.hpp"

#include <array>
#include <mutex>
#include <stdexcept>
#include <string>

#include "trot/framework/module.hpp"

namespace trot {
namespace {
struct Registry {
  std::mutex mutex;
  std::array<std::string, kMaxRepresentations> names;
  RepresentationId count = 0;
};
Registry& registry() {
  static Registry r;
  return r;
}
}  // namespace

RepresentationId detail::registerRepresentation(std::string_view name) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  for (RepresentationId i = 0; i < r.count; ++i)
    if (r.names[i] == name) return i;
  if (r.count >= kMaxRepresentations) throw std::length_error("too many representations; raise kMaxRepresentations");
  r.names[r.count] = std::string(name);
  return r.count++;
}

std::string_view representationName(RepresentationId id) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  return id < r.count ? std::string_view(r.names[id]) : std::string_view("?");
}

void ModuleContext::check(RepresentationId id, const std::bitset<kMaxRepresentations>& allowed, const char* verb) const {
  if (!allowed.test(id))
    throw std::logic_error("module " + std::string(module_) + " may not " + verb + " " +
                           std::string(representationName(id)) + ": it is not declared");
}

}  // namespace trot
