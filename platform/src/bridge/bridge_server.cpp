#include "trot/hal/bridge_server.hpp"

#include <poll.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <vector>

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
  struct Pending {
    std::unique_ptr<Peer> peer;
    TimeNs helloBy;
  };
  std::vector<Pending> pending;
  std::vector<pollfd> fds;
  while (static_cast<int>(peers_.size()) < count) {
    int wait = leftMs(deadline);
    if (wait <= 0) {
      std::string have;
      for (const auto& p : peers_) have += (have.empty() ? "" : ", ") + p->name;
      error = "bridge " + address_.text + ": only " + std::to_string(peers_.size()) + " of " + std::to_string(count) +
              " firmware processes connected within " + std::to_string(options_.admitTimeoutMs / 1000) + " s" +
              (have.empty() ? "" : " (" + have + ")");
      return false;
    }
    fds.assign(1, pollfd{listenFd_, POLLIN, 0});
    for (const Pending& p : pending) {
      fds.push_back(pollfd{p.peer->link.fd(), POLLIN, 0});
      wait = std::min(wait, leftMs(p.helloBy) + 1);
    }
    if (::poll(fds.data(), fds.size(), wait) < 0 && errno != EINTR) {
      error = "bridge " + address_.text + ": poll: " + std::strerror(errno);
      return false;
    }
    // Hellos first (their fds are fds[1..]), then the new connection, which joins the wait.
    for (std::size_t i = pending.size(); i-- > 0;) {
      const bool ready = (fds[i + 1].revents & (POLLIN | POLLHUP | POLLERR)) != 0;
      if (ready) {
        const Link::Status status = pending[i].peer->link.receive(std::max(0, leftMs(pending[i].helloBy)));
        greet(std::move(pending[i].peer), static_cast<int>(status), admit, plan);
      } else if (monotonicNs() >= pending[i].helloBy) {
        spdlog::warn("bridge {}: a connection did not say hello within {} ms; closed", address_.text,
                     options_.helloTimeoutMs);
      } else {
        continue;
      }
      pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(i));
    }
    if ((fds[0].revents & POLLIN) != 0) {
      const int fd = acceptOne(listenFd_, 0, error);
      if (fd < 0 && !error.empty()) return false;
      if (fd >= 0)
        pending.push_back(
            {std::make_unique<Peer>(fd), monotonicNs() + static_cast<TimeNs>(options_.helloTimeoutMs) * kNsPerMs});
    }
  }
  return true;
}

void Server::greet(std::unique_ptr<Peer> peer, int status, const Admit& admit, const Plan& plan) {
  const auto received = static_cast<Link::Status>(status);
  if (received != Link::Status::Ok) {
    // A frame that cannot be one (a payload size past the limit, a bad CRC) is not silence.
    spdlog::warn("bridge {}: a connection's first frame was refused ({}); closed", address_.text, statusName(received));
    return;
  }
  if (peer->link.header().kind != pb::Kind::Hello) {
    spdlog::warn("bridge {}: a connection sent frame kind {} before its hello; closed", address_.text,
                 static_cast<int>(peer->link.header().kind));
    return;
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
    return;
  }
  peer->slot = slot;
  peer->name = name;
  spdlog::info("bridge {}: {} connected", address_.text, name);
  peers_.push_back(std::move(peer));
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
  spdlog::warn("bridge {}: {} {} at step {}; removed from the session", address_.text, peer.name, reason,
               peer.sentStep);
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
    std::string reason = status == Link::Status::Timeout ? "went silent (stopped reading its frames for " +
                                                               std::to_string(options_.replyTimeoutMs) + " ms)"
                                                         : "disconnected (" + std::string(statusName(status)) + ")";
    // A firmware that left properly said why before closing: report that instead.
    pb::Bye bye;
    if (status == Link::Status::Closed && peer->link.receive(0) == Link::Status::Ok &&
        peer->link.header().kind == pb::Kind::Bye &&
        pb::decode(peer->link.payload(), peer->link.header().payloadSize, bye).ok())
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
        drop(*peer,
             std::string(status == Link::Status::Closed ? "disconnected" : "broke the protocol") + " (" +
                 std::string(statusName(status)) +
                 (peer->link.lastError().empty() ? "" : ": " + peer->link.lastError()) + ")",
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
      const pb::ParseResult parsed =
          header.kind == pb::Kind::Actuators
              ? pb::decode(peer->link.payload(), header.payloadSize, actuators)
              : pb::ParseResult{pb::Error::WrongKind, 5, "kind", static_cast<std::int64_t>(header.kind)};
      if (!parsed.ok()) {
        drop(*peer, "sent a bad " + std::string(pb::kindName(header.kind)) + " frame (" + parsed.message() + ")",
             departures);
        break;
      }
      if (header.sequence != peer->sentStep) continue;  // a late answer to an older step: skip it
      JointTargets targets;
      targets.angles = actuators.angles;
      targets.stiffness = actuators.stiffness;
      for (std::size_t i = 0; i < targets.motion.size() && i < actuators.motion.size(); ++i)
        targets.motion[i] = actuators.motion[i];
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
