#pragma once
// Where `trot-firmware --view ADDRESS` finds a live view: the host build links one in
// (tools/view/registration), which registers its factory before main(); the robot build has none.
#include <memory>
#include <string>

#include "trot/firmware/runtime.hpp"
#include "trot/framework/config.hpp"

namespace trot::firmware {

// A running view; it detaches from the runtime when destroyed.
class ViewService {
 public:
  virtual ~ViewService() = default;
  virtual std::string url() const = 0;
  // Lockstep only: the stepping thread, after each cognition cycle while the backend stands
  // still. The view may read the backend's simulator here, and waits while the page has paused
  // the run (or paces it to the page's speed).
  virtual void cycleDone() = 0;
  // The run is ending: a cycleDone waiting for the page returns, and no later one waits.
  virtual void release() = 0;
};

struct ViewRequest {
  Runtime& runtime;
  hal::Backend& backend;
  const Config& config;
  int team = 1;
  int player = 1;
  std::string address;  // HOST:PORT
};

// Null with `error` set when the view cannot start.
using ViewFactory = std::unique_ptr<ViewService> (*)(const ViewRequest& request, std::string& error);

void registerViewFactory(ViewFactory factory);
ViewFactory viewFactory();  // null: this build has no view

}  // namespace trot::firmware
