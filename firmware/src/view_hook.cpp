#include "trot/firmware/view_hook.hpp"

namespace trot::firmware {
namespace {
ViewFactory& slot() {
  static ViewFactory factory = nullptr;
  return factory;
}
}  // namespace

void registerViewFactory(ViewFactory factory) { slot() = factory; }
ViewFactory viewFactory() { return slot(); }

}  // namespace trot::firmware
