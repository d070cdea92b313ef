#include "trot/firmware/view_probe.hpp"

#include <algorithm>
#include <cstring>

#include "trot/representations/frame.hpp"
#include "trot/representations/network.hpp"

namespace trot::firmware {
namespace {

template <class T>
void copyIfWritten(const Blackboard& board, T& out) {
  if (board.has<T>()) out = board.get<T>();
}

template <class Pool>
std::uint64_t packetsOn(const Pool& pool, std::uint16_t port) {
  return static_cast<std::uint64_t>(
      std::count_if(pool.packets.begin(), pool.packets.end(), [port](const PacketRef& p) { return p.port == port; }));
}

}  // namespace

ViewProbe::ViewProbe(std::uint16_t teamPort)
    : teamPort_(teamPort),
      snapshots_(std::make_unique<LatestValue<RobotSnapshot>>()),
      camera_(std::make_unique<LatestValue<CameraShot>>()) {}

void ViewProbe::publish(const Blackboard& board, hal::TimeNs cycleCost) {
  if (board.has<NetworkOutbox>()) sent_ += packetsOn(board.get<NetworkOutbox>().pool, teamPort_);
  if (board.has<NetworkInbox>()) heard_ += packetsOn(board.get<NetworkInbox>().pool, teamPort_);
  RobotSnapshot& s = snapshots_->writeSlot();
  s.valid = true;
  s.cycle = board.get<FrameInfo>().cycle;
  s.time = board.get<FrameInfo>().time;
  s.cycleUs = static_cast<double>(cycleCost) / 1e3;
  copyIfWritten(board, s.identity);
  copyIfWritten(board, s.pose);
  copyIfWritten(board, s.ball);
  copyIfWritten(board, s.teamBall);
  copyIfWritten(board, s.game);
  copyIfWritten(board, s.mates);
  copyIfWritten(board, s.message);
  copyIfWritten(board, s.status);
  copyIfWritten(board, s.behavior);
  copyIfWritten(board, s.motion);
  copyIfWritten(board, s.ballPercept);
  copyIfWritten(board, s.landmarks);
  copyIfWritten(board, s.players);
  copyIfWritten(board, s.linePoints);
  copyIfWritten(board, s.camera);
  s.messagesSent = sent_;
  s.messagesHeard = heard_;
  snapshots_->publish();
  if (cameraWanted_.load(std::memory_order_relaxed)) copyCamera(board);
}

void ViewProbe::copyCamera(const Blackboard& board) {
  const auto& image = board.get<CameraImage>();
  const std::size_t bytes = std::size_t{image.width} * image.height * 2;
  if (image.yuyv == nullptr || bytes > hal::kMaxCameraBytes) return;
  CameraShot& shot = camera_->writeSlot();
  shot.sequence = image.sequence;
  shot.width = image.width;
  shot.height = image.height;
  std::memcpy(shot.yuyv.data(), image.yuyv, bytes);
  camera_->publish();
}

const RobotSnapshot& ViewProbe::latest() {
  snapshots_->update();
  return snapshots_->readSlot();
}

const CameraShot& ViewProbe::latestCamera() {
  camera_->update();
  return camera_->readSlot();
}

}  // namespace trot::firmware
