#pragma once
// The view of a live run: the robots' probes (firmware::ViewProbe) and, in a match, the truth
// the stepping thread publishes once per cognition frame. Readers are serialised by a lock the
// loops never take.
#include <memory>
#include <mutex>
#include <vector>

#include "trot/firmware/view_probe.hpp"
#include "trot/framework/field_model.hpp"
#include "trot/framework/latest_value.hpp"
#include "trot/view/source.hpp"
#include "trot/view/truth.hpp"
#include "trot/vision/color_table.hpp"

namespace trot::view {

struct LiveRobot {
  bool red = true;
  int player = 1;
  firmware::ViewProbe* probe = nullptr;  // null: the robot's firmware runs elsewhere
};

class LiveSource final : public ViewSource {
 public:
  // `info`: what the page shows as the run's title (teams, seed, length); `table` the robots'
  // colour table (may be null).
  LiveSource(const FieldModel& field, std::vector<LiveRobot> robots, double speed, nlohmann::json info,
             std::shared_ptr<const vision::ColorTable> table);

  // The stepping thread (one writer).
  void publishTruth(const FieldTruth& truth);

  nlohmann::json info() override;
  nlohmann::json state() override;
  bool camera(int robot, std::string& out) override;
  ViewControls& controls() override { return controls_; }

 private:
  nlohmann::json robotEntry(std::size_t index, const nlohmann::json& truthRobots);

  nlohmann::json info_;
  std::vector<LiveRobot> robots_;
  std::shared_ptr<const vision::ColorTable> table_;
  ViewControls controls_;
  std::unique_ptr<LatestValue<FieldTruth>> truth_;
  std::mutex readers_;
  int cameraRobot_ = -1;
};

}  // namespace trot::view
