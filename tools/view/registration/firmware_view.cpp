// The live view of one trot-firmware process: its probe, a live source and the server.
// Registered before main() in the executables that link this object. Over the simulator backend
// in lockstep the page's controls pace the run and the page shows the truth (the ball and the
// robot as the simulator has them) beside the robot's beliefs.
#include <algorithm>
#include <memory>

#include "trot/firmware/view_hook.hpp"
#include "trot/firmware/view_probe.hpp"
#include "trot/framework/field_model.hpp"
#include "trot/sim/sim_backend.hpp"
#include "trot/view/camera_frame.hpp"
#include "trot/view/live_source.hpp"
#include "trot/view/server.hpp"
#include "trot/view/world_truth.hpp"

namespace {
using namespace trot;

class FirmwareView final : public firmware::ViewService {
 public:
  explicit FirmwareView(const firmware::ViewRequest& r)
      : runtime_(r.runtime),
        sim_(dynamic_cast<sim::SimBackend*>(&r.backend)),
        controlled_(sim_ != nullptr && r.backend.ownsTime()),
        probe_(static_cast<std::uint16_t>(r.config.getInt("network.team_port_base") + r.team)),
        field_(loadField(defaultFieldPath())),
        source_(field_, {{red(), r.player, &probe_}}, 0.0, info(r), colorTable(r.config)),
        server_(source_) {}
  ~FirmwareView() override {
    source_.controls().release();
    runtime_.attachView(nullptr);
  }
  FirmwareView(const FirmwareView&) = delete;
  FirmwareView& operator=(const FirmwareView&) = delete;

  bool start(const std::string& address, std::string& error) {
    runtime_.attachView(&probe_);
    return server_.start(address, error);
  }
  std::string url() const override { return server_.url(); }

  // The probe has one reader, the page's server: the time comes from the backend's clock.
  void cycleDone() override {
    if (!controlled_) return;
    const double time = static_cast<double>(sim_->clock().now()) * 1e-9;
    publishTruth(time);
    source_.controls().frameDone(time);
  }
  void release() override { source_.controls().release(); }

 private:
  bool red() const { return sim_ == nullptr || sim_->world().robot(0).team == sim::Uniform::Red; }

  nlohmann::json info(const firmware::ViewRequest& r) const {
    return {{"title", "trot-firmware team " + std::to_string(r.team) + " player " + std::to_string(r.player) +
                          (sim_ != nullptr ? " (simulator)" : "")},
            {"controls", controlled_}};
  }
  static std::shared_ptr<const vision::ColorTable> colorTable(const Config& config) {
    std::string error;
    auto table = view::robotColorTable(config, error);
    return error.empty() ? table : nullptr;  // the camera is shown without classes
  }

  // The simulator's ball and robots; a single firmware's world has no referee (the page shows
  // the game state the robot obeys).
  void publishTruth(double time) {
    truth_.valid = true;
    truth_.refereed = false;
    truth_.time = time;
    view::copyWorldTruth(sim_->world(), {}, truth_);
    source_.publishTruth(truth_);
  }

  firmware::Runtime& runtime_;
  sim::SimBackend* sim_;  // null: the robot's hardware or a bridge, no truth
  // Only a firmware that owns its simulator's time is paced by its page: over the bridge the
  // match's page has the controls, and a pause here would stall the match.
  bool controlled_;
  firmware::ViewProbe probe_;
  FieldModel field_;
  view::LiveSource source_;
  view::ViewServer server_;
  view::FieldTruth truth_;
};

std::unique_ptr<firmware::ViewService> makeView(const firmware::ViewRequest& request, std::string& error) {
  auto view = std::make_unique<FirmwareView>(request);
  if (!view->start(request.address, error)) return nullptr;
  return view;
}

const bool registered = [] {
  firmware::registerViewFactory(makeView);
  return true;
}();

}  // namespace
