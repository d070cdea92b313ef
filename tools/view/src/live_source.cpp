#include "trot/view/live_source.hpp"

#include "trot/view/camera_frame.hpp"
#include "trot/view/view_json.hpp"

namespace trot::view {

LiveSource::LiveSource(const FieldModel& field, std::vector<LiveRobot> robots, double speed, nlohmann::json info,
                       std::shared_ptr<const vision::ColorTable> table)
    : info_(std::move(info)),
      robots_(std::move(robots)),
      table_(std::move(table)),
      controls_(speed),
      truth_(std::make_unique<LatestValue<FieldTruth>>()) {
  info_["mode"] = "live";
  info_["field"] = fieldJson(field);
}

void LiveSource::publishTruth(const FieldTruth& truth) { truth_->publish(truth); }

nlohmann::json LiveSource::info() { return info_; }

nlohmann::json LiveSource::robotEntry(std::size_t index, const nlohmann::json& truthRobots) {
  const LiveRobot& robot = robots_[index];
  nlohmann::json entry = {
      {"name", robotName(robot.red, robot.player)}, {"team", robot.red ? "red" : "blue"}, {"player", robot.player}};
  if (index < truthRobots.size()) entry["truth"] = truthRobots[index];
  if (robot.probe != nullptr) entry.update(robotJson(robot.probe->latest()));
  return entry;
}

nlohmann::json LiveSource::state() {
  const std::lock_guard lock(readers_);
  truth_->update();
  const FieldTruth& truth = truth_->readSlot();
  nlohmann::json j = truth.valid ? truthJson(truth) : nlohmann::json::object();
  const nlohmann::json truthRobots = truth.valid ? j["robots"] : nlohmann::json::array();
  j["truth"] = truth.valid;
  nlohmann::json robots = nlohmann::json::array();
  for (std::size_t i = 0; i < robots_.size(); ++i) robots.push_back(robotEntry(i, truthRobots));
  j["robots"] = robots;
  // Without a referee, the state the first robot obeys.
  if (!j.contains("state"))
    for (const nlohmann::json& robot : robots)
      if (robot.contains("game")) {
        j["state"] = robot["game"]["state"];
        break;
      }
  j["controls"] = controls_.json();
  return j;
}

bool LiveSource::camera(int robot, std::string& out) {
  const std::lock_guard lock(readers_);
  if (robot < 0 || robot >= static_cast<int>(robots_.size())) return false;
  firmware::ViewProbe* probe = robots_[static_cast<std::size_t>(robot)].probe;
  if (probe == nullptr) return false;
  if (cameraRobot_ != robot) {
    if (cameraRobot_ >= 0) {
      if (auto* old = robots_[static_cast<std::size_t>(cameraRobot_)].probe; old != nullptr) old->wantCamera(false);
    }
    probe->wantCamera(true);
    cameraRobot_ = robot;
  }
  const firmware::CameraShot& shot = probe->latestCamera();
  if (shot.sequence == 0 && shot.width == 0) return false;
  out = cameraFrame(shot, table_.get(), probe->latest());
  return true;
}

}  // namespace trot::view
