// The live view of one trot-firmware process: its probe, a live source without truth or
// controls, and the server. Registered before main() in the executables that link this object.
#include <memory>

#include "trot/firmware/view_hook.hpp"
#include "trot/firmware/view_probe.hpp"
#include "trot/framework/field_model.hpp"
#include "trot/view/camera_frame.hpp"
#include "trot/view/live_source.hpp"
#include "trot/view/server.hpp"

namespace {
using namespace trot;

class FirmwareView final : public firmware::ViewService {
 public:
  explicit FirmwareView(const firmware::ViewRequest& r)
      : runtime_(r.runtime),
        probe_(static_cast<std::uint16_t>(r.config.getInt("network.team_port_base") + r.team)),
        field_(loadField(defaultFieldPath())),
        source_(field_, {{true, r.player, &probe_}}, 0.0, info(r), colorTable(r.config)),
        server_(source_) {}
  ~FirmwareView() override { runtime_.attachView(nullptr); }
  FirmwareView(const FirmwareView&) = delete;
  FirmwareView& operator=(const FirmwareView&) = delete;

  bool start(const std::string& address, std::string& error) {
    runtime_.attachView(&probe_);
    return server_.start(address, error);
  }
  std::string url() const override { return server_.url(); }

 private:
  static nlohmann::json info(const firmware::ViewRequest& r) {
    return {{"title", "trot-firmware team " + std::to_string(r.team) + " player " + std::to_string(r.player)},
            {"controls", false}};
  }
  static std::shared_ptr<const vision::ColorTable> colorTable(const Config& config) {
    std::string error;
    auto table = view::robotColorTable(config, error);
    return error.empty() ? table : nullptr;  // the camera is shown without classes
  }

  firmware::Runtime& runtime_;
  firmware::ViewProbe probe_;
  FieldModel field_;
  view::LiveSource source_;
  view::ViewServer server_;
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
