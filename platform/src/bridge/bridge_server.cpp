#include "trot/hal/bridge_server.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <vector>
#include <ctime>

#include <spdlog/spdlog.h>
#include "trot/hal/monotonic_clock.hpp"

namespace trot::hal::bridge {
namespace pb = protocol::bridge;
namespace {
int leftMs(TimeNs deadline) { return static_cast<int>(std::max<TimeNs>(0, deadline - monotonicNs()) / kNsPerMs); }
}  // namespace

struct Server::Peer {
  explicit Peer(int fd) : link(fd) {}
  Link link;
  int slot = -1;
  std::string name;
  Backend* backend = nullptr;
  bool awaitingReply = false;
  std::uint32_t sentStep = 0;
};

Server::Server(ServerOptions options) : options_(options) {}

Server::~Server() {
  if (listenFd_ >= 0) ::close(listenFd_);
  if (address_.unixSocket && !address_.path.empty()) ::unlink(address_.path.c_str());
}

bool Server::listen(const std::string& address, std::string& error) {
  if (!parseAddress(address, address_, error)) return false;
  listenFd_ = listenOn(address_, error);
  return listenFd_ >= 0;
}

bool Server::admit(int count, const Admit& admit, const Plan& plan, std::string& error) {
  const TimeNs deadline = monotonicNs() + static_cast<TimeNs>(options_.admitTimeoutMs) * kNsPerMs;
  while (static_cast<int>(peers_.size()) < count) {
    const int left = leftMs(deadline);
    if (left <= 0) {
      std::string have;
      for (const auto& p : peers_) have += (have.empty() ? "" : ", ") + p->name;
      error = "bridge " + address_.text + ": only " + std::to_string(peers_.size()) + " of " + std::to_string(count) +
              " firmware processes connected within " + std::to_string(options_.admitTimeoutMs / 1000) + " s" +
              (have.empty() ? "" : " (" + have + ")");
      return false;
    }
    const int fd = acceptOne(listenFd_, left, error);
    if (fd < 0) {
      if (!error.empty()) return false;
      continue;
    }
    auto peer = std::make_unique<Peer>(fd);
    if (peer->link.receive(options_.helloTimeoutMs) != Link::Status::Ok || peer->link.header().kind != pb::Kind::Hello) {
      spdlog::warn("bridge {}: a connection did not say hello within {} ms; closed", address_.text, options_.helloTimeoutMs);
      continue;
    }
    pb::Hello hello;
    const pb::ParseResult parsed = pb::decode(peer->link.payload(), peer->link.header().payloadSize, hello);
    pb::Welcome welcome;
    welcome.cameraWidth = options_.cameraWidth;
    welcome.cameraHeight = options_.cameraHeight;
    welcome.motionPeriodUs = static_cast<std::uint32_t>(options_.motionPeriod / kNsPerUs);
    welcome.cameraPeriodUs = static_cast<std::uint32_t>(options_.cameraPeriod / kNsPerUs);
    welcome.lockstep = true;
    std::string name;
    std::string reason;
    int slot = -1;
    if (!parsed.ok()) {
      reason = "bad hello: " + parsed.message();
    } else {
      slot = admit(hello, name, reason);
      if (slot >= 0 && find(slot) != nullptr) {
        reason = name + " is already connected";
        slot = -1;
      }
    }
    welcome.accepted = slot >= 0;
    pb::setText(welcome.text, welcome.accepted ? name : reason);
    if (welcome.accepted) welcome.network = plan(slot);
    (void)peer->link.send(pb::Kind::Welcome, 0, pb::encode(welcome, peer->link.sendPayload()), 1000);
    if (!welcome.accepted) {
      spdlog::warn("bridge {}: refused team {} player {}: {}", address_.text, hello.team, hello.player, reason);
      continue;
    }
    peer->slot = slot;
    peer->name = name;
    spdlog::info("bridge {}: {} connected", address_.text, name);
    peers_.push_back(std::move(peer));
  }
  return true;
}

void Server::attach(int slot, Backend& backend) {
  if (Peer* p = find(slot)) p->backend = &backend;
}

Server::Peer* Server::find(int slot) {
  for (auto& p : peers_)
    if (p->slot == slot && p->link.open()) return p.get();
  return nullptr;
}

void Server::drop(Peer& peer, std::string reason, std::vector<Departure>& departures) {
  departures.push_back({peer.slot, peer.name, peer.sentStep, reason});
  spdlog::warn("bridge {}: {} {} at step {}; removed from the session", address_.text, peer.name, reason, peer.sentStep);
  pb::Bye bye;
  bye.reason = pb::ByeReason::Removed;
  pb::setText(bye.text, reason);
  (void)peer.link.send(pb::Kind::Bye, peer.sentStep, pb::encode(bye, peer.link.sendPayload()), 50);
  peer.link.close();
  peer.awaitingReply = false;
}

void Server::sendStep() {
  ++steps_;
  for (auto& peer : peers_) {
    if (!peer->link.open() || peer->backend == nullptr) continue;
    Backend& b = *peer->backend;
    JointSensorFrame joints;
    if (!b.jointSensors().waitFrame(joints, b.clock().now())) continue;
    peer->sentStep = static_cast<std::uint32_t>(joints.sequence);
    CameraFrame frame;
    const bool withFrame = b.camera().waitFrame(frame, b.clock().now());
    Link::Status status = Link::Status::Ok;
    if (withFrame) {
      pb::CameraHeader camera;
      camera.timestamp = frame.timestamp;
      camera.width = frame.width;
      camera.height = frame.height;
      std::uint8_t* payload = peer->link.sendPayload();
      pb::encode(camera, payload);
      std::memcpy(payload + pb::kCameraHeaderSize, frame.yuyv, frame.bytes());
      status = peer->link.send(pb::Kind::Camera, static_cast<std::uint32_t>(frame.sequence),
                               pb::kCameraHeaderSize + frame.bytes(), options_.replyTimeoutMs);
    }
    // Every block of sound the robot's microphones made since the last step goes before its sensors.
    AudioBlock block;
    while (status == Link::Status::Ok && b.microphones().read(block))
      status = peer->link.send(pb::Kind::Audio, static_cast<std::uint32_t>(block.sequence),
                               pb::encode(block, peer->link.sendPayload()), options_.replyTimeoutMs);
    if (status == Link::Status::Ok) {
      pb::Sensors sensors;
      sensors.time = joints.timestamp;
      sensors.angles = joints.angles;
      const ImuSample imu = b.imu().read();
      sensors.acceleration = imu.acceleration;
      sensors.gyro = imu.gyro;
      const PsdSample psd = b.distanceSensors().read();
      sensors.chestMm = psd.chestMm;
      sensors.headMm = psd.headMm;
      sensors.chestValid = psd.chestValid;
      sensors.headValid = psd.headValid;
      const ButtonState buttons = b.buttons().read();
      for (std::size_t i = 0; i < kButtonCount; ++i)
        if (buttons.pressed[i]) sensors.buttons = static_cast<std::uint8_t>(sensors.buttons | (1U << i));
      sensors.cameraFrame = withFrame;
      status = peer->link.send(pb::Kind::Sensors, peer->sentStep, pb::encode(sensors, peer->link.sendPayload()),
                               options_.replyTimeoutMs);
    }
    if (status == Link::Status::Ok) {
      peer->awaitingReply = true;
      continue;
    }
    std::string reason = status == Link::Status::Timeout
                             ? "went silent (stopped reading its frames for " + std::to_string(options_.replyTimeoutMs) + " ms)"
                             : "disconnected (" + std::string(statusName(status)) + ")";
    // A firmware that left properly said why before closing: report that instead.
    pb::Bye bye;
    if (status == Link::Status::Closed && peer->link.receive(0) == Link::Status::Ok &&
        peer->link.header().kind == pb::Kind::Bye && pb::decode(peer->link.payload(), peer->link.header().payloadSize, bye).ok())
      reason = "said goodbye (" + std::string(pb::text(bye.text)) + ")";
    drop(*peer, reason, pendingDepartures_);
  }
}

void Server::collectReplies(std::vector<Departure>& departures) {
  for (auto& d : pendingDepartures_) departures.push_back(std::move(d));
  pendingDepartures_.clear();
  const TimeNs deadline = monotonicNs() + static_cast<TimeNs>(options_.replyTimeoutMs) * kNsPerMs;
  for (auto& peer : peers_) {
    while (peer->awaitingReply) {
      const Link::Status status = peer->link.receive(leftMs(deadline));
      if (status == Link::Status::Timeout) {
        drop(*peer, "went silent (no reply within " + std::to_string(options_.replyTimeoutMs) + " ms)", departures);
        break;
      }
      if (status != Link::Status::Ok) {
        drop(*peer, std::string(status == Link::Status::Closed ? "disconnected" : "broke the protocol") + " (" +
                        std::string(statusName(status)) + (peer->link.lastError().empty() ? "" : ": " + peer->link.lastError()) + ")",
             departures);
        break;
      }
      const pb::Header& header = peer->link.header();
      if (header.kind == pb::Kind::Bye) {
        pb::Bye bye;
        const bool ok = pb::decode(peer->link.payload(), header.payloadSize, bye).ok();
        drop(*peer, "said goodbye (" + std::string(ok ? pb::text(bye.text) : "unreadable reason") + ")", departures);
        break;
      }
      pb::Actuators actuators;
      const pb::ParseResult parsed = header.kind == pb::Kind::Actuators
                                         ? pb::decode(peer->link.payload(), header.payloadSize, actuators)
                                         : pb::ParseResult{pb::Error::WrongKind, 5, "kind", static_cast<std::int64_t>(header.kind)};
      if (!parsed.ok()) {
        drop(*peer, "sent a bad " + std::string(pb::kindName(header.kind)) + " frame (" + parsed.message() + ")", departures);
        break;
      }
      if (header.sequence != peer->sentStep) continue;  // a late answer to an older step: skip it
      JointTargets targets;
      targets.angles = actuators.angles;
      targets.stiffness = actuators.stiffness;
      for (std::size_t i = 0; i < targets.motion.size() && i < actuators.motion.size(); ++i) targets.motion[i] = actuators.motion[i];
      targets.motionStep = actuators.motionStep;
      peer->backend->jointActuators().write(targets);
      LedState leds;
      leds.intensity = actuators.leds;
      peer->backend->leds().write(leds);
      peer->awaitingReply = false;
    }
  }
}

void Server::finish(pb::ByeReason reason, std::string_view text) {
  for (auto& peer : peers_) {
    if (!peer->link.open()) continue;
    pb::Bye bye;
    bye.reason = reason;
    pb::setText(bye.text, text);
    (void)peer->link.send(pb::Kind::Bye, peer->sentStep, pb::encode(bye, peer->link.sendPayload()), 200);
    peer->link.close();
  }
}

void Server::forgetDeparted() {
  std::erase_if(peers_, [](const std::unique_ptr<Peer>& p) { return !p->link.open(); });
}

int Server::connected() const {
  int n = 0;
  for (const auto& p : peers_) n += p->link.open() ? 1 : 0;
  return n;
}

bool Server::isConnected(int slot) const {
  for (const auto& p : peers_)
    if (p->slot == slot) return p->link.open();
  return false;
}

std::vector<int> Server::slots() const {
  std::vector<int> s;
  for (const auto& p : peers_) s.push_back(p->slot);
  return s;
}

}  // namespace trot::hal::bridge
