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

void fillSnapshot(const Blackboard& board, RobotSnapshot& s) {
  s.valid = true;
  s.cycle = board.get<FrameInfo>().cycle;
  s.time = board.get<FrameInfo>().time;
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
}

bool copyCameraShot(const Blackboard& board, CameraShot& shot) {
  if (!board.has<CameraImage>()) return false;
  const auto& image = board.get<CameraImage>();
  const std::size_t bytes = std::size_t{image.width} * image.height * 2;
  if (image.yuyv == nullptr || bytes > hal::kMaxCameraBytes) return false;
  shot.sequence = image.sequence;
  shot.width = image.width;
  shot.height = image.height;
  std::memcpy(shot.yuyv.data(), image.yuyv, bytes);
  return true;
}

std::uint64_t teamPacketsSent(const Blackboard& board, std::uint16_t teamPort) {
  return board.has<NetworkOutbox>() ? packetsOn(board.get<NetworkOutbox>().pool, teamPort) : 0;
}

std::uint64_t teamPacketsHeard(const Blackboard& board, std::uint16_t teamPort) {
  return board.has<NetworkInbox>() ? packetsOn(board.get<NetworkInbox>().pool, teamPort) : 0;
}

ViewProbe::ViewProbe(std::uint16_t teamPort)
    : teamPort_(teamPort),
      snapshots_(std::make_unique<LatestValue<RobotSnapshot>>()),
      camera_(std::make_unique<LatestValue<CameraShot>>()) {}

void ViewProbe::publish(const Blackboard& board, hal::TimeNs cycleCost) {
  sent_ += teamPacketsSent(board, teamPort_);
  heard_ += teamPacketsHeard(board, teamPort_);
  RobotSnapshot& s = snapshots_->writeSlot();
  fillSnapshot(board, s);
  s.cycleUs = static_cast<double>(cycleCost) / 1e3;
  s.messagesSent = sent_;
  s.messagesHeard = heard_;
  snapshots_->publish();
  if (cameraWanted_.load(std::memory_order_relaxed)) copyCamera(board);
}

void ViewProbe::copyCamera(const Blackboard& board) {
  if (copyCameraShot(board, camera_->writeSlot())) camera_->publish();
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
