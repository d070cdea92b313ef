#include "trot/view/robot_log_replay.hpp"

#include <algorithm>
#include <stdexcept>

#include "trot/firmware/config_schema.hpp"
#include "trot/firmware/log_channels.hpp"
#include "trot/representations/audio.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/network.hpp"
#include "trot/view/camera_frame.hpp"

namespace trot::view {

RobotLogReplay::RobotLogReplay(const std::string& path) : path_(path), log_(firmware::readCycleLog(path)) {
  const firmware::LogHeader header = firmware::logHeaderOf(log_, path);
  const ConfigSchema schema = firmware::makeConfigSchema();
  Config config(schema);
  config.applyYaml(header.config, path + " (config in header)");
  std::string error;
  table_ = robotColorTable(config, error);  // no table: the camera shows no classes
  addRepresentations();
  index(static_cast<std::uint16_t>(config.getInt("network.team_port_base") + header.team));
}

// What the snapshot copies, and what the index and the camera read.
void RobotLogReplay::addRepresentations() {
  board_.add<FrameInfo>();
  board_.add<CameraImage>();
  board_.add<NetworkInbox>();
  board_.add<NetworkOutbox>();
  board_.add<RobotIdentity>();
  board_.add<RobotPose>();
  board_.add<BallModel>();
  board_.add<TeamBall>();
  board_.add<GameState>();
  board_.add<TeammateStates>();
  board_.add<TeamMessageFields>();
  board_.add<BehaviorStatus>();
  board_.add<MotionRequest>();
  board_.add<BallPercept>();
  board_.add<LandmarkPercepts>();
  board_.add<PlayerPercepts>();
  board_.add<LinePointPercepts>();
  board_.add<CameraPose>();
}

void RobotLogReplay::decode(std::size_t frame) {
  const firmware::LogFrame& f = log_.frames[frame];
  if (!firmware::decodeCycle(f.payload, f.size, decoded_))
    throw std::runtime_error(path_ + ": undecodable cognition frame at byte " + std::to_string(f.offset));
  board_.get<CameraImage>() = {};  // only some cycles carry the image
  for (const auto& section : decoded_.sections) {
    const firmware::LogChannel* channel = firmware::findLogChannel(section.name);
    if (channel == nullptr || !board_.has(channel->id)) continue;
    ByteReader in(section.data, section.size);
    channel->read(in, board_);
  }
}

void RobotLogReplay::index(std::uint16_t teamPort) {
  std::uint64_t sent = 0, heard = 0;
  for (std::size_t i = 0; i < log_.frames.size(); ++i) {
    if (log_.frames[i].kind != firmware::FrameKind::Cognition) continue;
    decode(i);
    sent += firmware::teamPacketsSent(board_, teamPort);
    heard += firmware::teamPacketsHeard(board_, teamPort);
    const double t = static_cast<double>(board_.get<FrameInfo>().time) * 1e-9;
    if (!cycles_.empty() && t < cycles_.back().t)
      throw std::runtime_error(path_ + ": the clock goes backwards at byte " + std::to_string(log_.frames[i].offset));
    cycles_.push_back({t, i, sent, heard, board_.get<CameraImage>().yuyv != nullptr});
  }
}

std::size_t RobotLogReplay::images() const {
  return static_cast<std::size_t>(
      std::count_if(cycles_.begin(), cycles_.end(), [](const Cycle& c) { return c.image; }));
}

std::size_t RobotLogReplay::cycleAt(double t) const {
  const auto after =
      std::upper_bound(cycles_.begin(), cycles_.end(), t + 1e-9, [](double v, const Cycle& c) { return v < c.t; });
  return after == cycles_.begin() ? cycles_.size() : static_cast<std::size_t>(after - cycles_.begin()) - 1;
}

void RobotLogReplay::snapshotOf(const Cycle& c, firmware::RobotSnapshot& out) {
  decode(c.frame);
  out = {};
  firmware::fillSnapshot(board_, out);
  // The engine's report is not logged: the running behaviour stands in for its path.
  std::copy(out.status.behavior.begin(), out.status.behavior.end(), out.behavior.path.begin());
  out.behavior.state = out.status.state;
  out.messagesSent = c.sent;
  out.messagesHeard = c.heard;
}

bool RobotLogReplay::snapshotAt(double t, firmware::RobotSnapshot& out) {
  const std::size_t i = cycleAt(t);
  if (i == cycles_.size()) return false;
  snapshotOf(cycles_[i], out);
  return true;
}

bool RobotLogReplay::cameraAt(double t, double maxAgeS, firmware::CameraShot& shot, firmware::RobotSnapshot& at) {
  const std::size_t newest = cycleAt(t);
  if (newest == cycles_.size()) return false;
  for (auto i = static_cast<std::ptrdiff_t>(newest); i >= 0; --i) {
    const Cycle& c = cycles_[static_cast<std::size_t>(i)];
    if (t - c.t > maxAgeS) break;
    if (!c.image) continue;
    snapshotOf(c, at);
    return firmware::copyCameraShot(board_, shot);
  }
  return false;
}

}  // namespace trot::view
