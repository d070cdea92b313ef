#include "match_network.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace trot::tools {
namespace {
constexpr std::size_t kInFlightCapacity = 1024;

sockaddr_in socketAddress(std::uint32_t address, std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(address);
  return a;
}
}  // namespace

MatchNetwork::MatchNetwork(sim::Referee& referee, MatchNetworkOptions options, std::uint64_t seed)
    : referee_(referee), options_(options), rng_(Rng::stream(seed, 77)), inFlight_(kInFlightCapacity) {
  robots_.reserve(sim::kMaxSceneRobots);
}

MatchNetwork::~MatchNetwork() {
  for (int fd : hubFds_)
    if (fd >= 0) ::close(fd);
  if (sendFd_ >= 0) ::close(sendFd_);
}

void MatchNetwork::addInProcess(int team, sim::SimBackend* backend) {
  Robot r;
  r.team = team;
  r.backend = backend;
  robots_.push_back(r);
}

void MatchNetwork::addExternal(int team, int player) {
  Robot r;
  r.team = team;
  r.player = player;
  r.address = robotAddress(team, player);
  robots_.push_back(r);
}

bool MatchNetwork::openHub(std::string& error) {
  hubPorts_ = {static_cast<std::uint16_t>(options_.teamPortBase + referee_.teamNumber(sim::Uniform::Red)),
               static_cast<std::uint16_t>(options_.teamPortBase + referee_.teamNumber(sim::Uniform::Blue)), options_.returnPort};
  for (std::size_t i = 0; i < hubFds_.size(); ++i) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    const sockaddr_in a = socketAddress(INADDR_LOOPBACK, hubPorts_[i]);
    if (fd < 0 || ::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
      error = "match network: cannot bind 127.0.0.1:" + std::to_string(hubPorts_[i]) + " (" + std::strerror(errno) +
              "); another match may use these ports: choose others with --team-port-base / --return-port";
      if (fd >= 0) ::close(fd);
      return false;
    }
    hubFds_[i] = fd;
  }
  sendFd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (sendFd_ < 0) {
    error = std::string("match network: socket: ") + std::strerror(errno);
    return false;
  }
  return true;
}

void MatchNetwork::route(int from, std::uint16_t port, const std::uint8_t* data, std::size_t size) {
  Robot& r = robots_[static_cast<std::size_t>(from)];
  if (r.queued >= r.outbox.size() || size > hal::kMaxDatagramBytes) {
    ++r.overflowed;  // this robot's own counter: robots may run on parallel threads
    return;
  }
  hal::Datagram& d = r.outbox[r.queued++];
  std::memcpy(d.data.data(), data, size);
  d.size = static_cast<std::uint16_t>(size);
  d.port = port;
}

void MatchNetwork::fromRobot(int from, std::uint16_t port, const std::uint8_t* data, std::size_t size, double now) {
  if (port == options_.returnPort) {
    referee_.receiveReturn(data, size);
    return;
  }
  const Robot& sender = robots_[static_cast<std::size_t>(from)];
  if (port != options_.teamPortBase + sender.team) return;  // nobody listens there
  // The GameController hears every team message and counts it against the team's budget.
  referee_.countTeamMessage(sender.team == referee_.teamNumber(sim::Uniform::Red) ? sim::Uniform::Red : sim::Uniform::Blue);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const Robot& target = robots_[i];
    if (static_cast<int>(i) == from || target.team != sender.team || target.removed) continue;
    if (options_.teamLoss > 0.0 && rng_.chance(options_.teamLoss)) {
      ++lost_;
      continue;
    }
    if (inFlightCount_ == inFlight_.size()) {
      ++overflowed_;
      continue;
    }
    InFlight& f = inFlight_[(inFlightHead_ + inFlightCount_++) % inFlight_.size()];
    f.due = now + options_.teamLatencyS;
    f.target = static_cast<int>(i);
    std::memcpy(f.datagram.data.data(), data, size);
    f.datagram.size = static_cast<std::uint16_t>(size);
    f.datagram.port = port;
  }
}

void MatchNetwork::deliver(int target, const hal::Datagram& d, bool teamMessage) {
  Robot& r = robots_[static_cast<std::size_t>(target)];
  if (r.removed) return;
  if (teamMessage) ++delivered_;
  if (r.backend != nullptr) {
    r.backend->memoryNetwork().deliver(d.port, d.data.data(), d.size);
    return;
  }
  if (sendFd_ < 0) return;
  const sockaddr_in a = socketAddress(r.address, d.port);
  ::sendto(sendFd_, d.data.data(), d.size, 0, reinterpret_cast<const sockaddr*>(&a), sizeof a);
}

void MatchNetwork::receiveHub(double now) {
  for (std::size_t h = 0; h < hubFds_.size(); ++h) {
    if (hubFds_[h] < 0) continue;
    for (;;) {
      hal::Datagram d;
      sockaddr_in source{};
      socklen_t length = sizeof source;
      const ssize_t n = ::recvfrom(hubFds_[h], d.data.data(), d.data.size(), 0, reinterpret_cast<sockaddr*>(&source), &length);
      if (n < 0) break;
      const std::uint32_t from = ntohl(source.sin_addr.s_addr);
      int index = -1;
      for (std::size_t i = 0; i < robots_.size(); ++i)
        if (robots_[i].backend == nullptr && robots_[i].address == from) index = static_cast<int>(i);
      if (index < 0 || robots_[static_cast<std::size_t>(index)].removed) continue;  // not a robot of this match
      fromRobot(index, hubPorts_[h], d.data.data(), static_cast<std::size_t>(n), now);
    }
  }
}

void MatchNetwork::pump(double simTime) {
  receiveHub(simTime);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = robots_[i];
    for (std::size_t k = 0; k < r.queued; ++k)
      fromRobot(static_cast<int>(i), r.outbox[k].port, r.outbox[k].data.data(), r.outbox[k].size, simTime);
    r.queued = 0;
  }
  while (inFlightCount_ > 0 && inFlight_[inFlightHead_].due <= simTime + 1e-9) {
    const InFlight& f = inFlight_[inFlightHead_];
    deliver(f.target, f.datagram, true);
    inFlightHead_ = (inFlightHead_ + 1) % inFlight_.size();
    --inFlightCount_;
  }
}

void MatchNetwork::broadcastGameController(const std::uint8_t* data, std::size_t size) {
  hal::Datagram d;
  std::memcpy(d.data.data(), data, std::min(size, d.data.size()));
  d.size = static_cast<std::uint16_t>(std::min(size, d.data.size()));
  d.port = options_.gameControllerPort;
  for (std::size_t i = 0; i < robots_.size(); ++i) deliver(static_cast<int>(i), d, false);
}

void MatchNetwork::remove(int robot) { robots_[static_cast<std::size_t>(robot)].removed = true; }

std::uint64_t MatchNetwork::overflowed() const {
  std::uint64_t n = overflowed_;
  for (const auto& r : robots_) n += r.overflowed;
  return n;
}

}  // namespace trot::tools
