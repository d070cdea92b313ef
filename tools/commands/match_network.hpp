#pragma once
// The match's network: the medium between the robots, the referee's GameController and its
// return port. In-process robots exchange the real packet bytes through their sim backends'
// memory networks; firmware processes over the bridge use real UDP on loopback, each robot on
// its own address 127.0.T.P, with the hub on 127.0.0.1 forwarding team messages to teammates.
// Both kinds meet here, so a team can mix them. Loss and latency (simulated time) are applied
// to team messages on the way.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "trot/hal/types.hpp"
#include "trot/sim/memory_network.hpp"
#include "trot/sim/referee.hpp"
#include "trot/sim/sim_backend.hpp"
#include "trot/util/rng.hpp"

namespace trot::tools {

struct MatchNetworkOptions {
  double teamLoss = 0.0;       // fraction of team messages dropped
  double teamLatencyS = 0.0;   // simulated seconds a team message takes
  std::uint16_t gameControllerPort = protocol::gc::kDataPort;
  std::uint16_t returnPort = protocol::gc::kReturnPort;
  std::uint16_t teamPortBase = 10000;
};

class MatchNetwork final : public sim::PacketRouter {
 public:
  MatchNetwork(sim::Referee& referee, MatchNetworkOptions options, std::uint64_t seed);
  ~MatchNetwork() override;
  MatchNetwork(const MatchNetwork&) = delete;
  MatchNetwork& operator=(const MatchNetwork&) = delete;

  // Robots in world index order: in-process (through its backend's memory network) or a
  // firmware process at its own loopback address.
  void addInProcess(int team, sim::SimBackend* backend);
  void addExternal(int team, int player);
  // Binds the hub (team ports of both teams and the return port on 127.0.0.1); needed only
  // when external robots play.
  bool openHub(std::string& error);
  static std::uint32_t robotAddress(int team, int player) {
    return (127U << 24) | (static_cast<std::uint32_t>(team) << 8) | static_cast<std::uint32_t>(player);
  }

  // From robot `from`'s cognition. It only queues into that robot's own outbox, so robots may
  // run on parallel threads; pump() moves everything on.
  void route(int from, std::uint16_t port, const std::uint8_t* data, std::size_t size) override;
  // Serially, once per step after every robot ran: hub datagrams in, outboxes routed (with loss
  // and latency), due messages delivered.
  void pump(double simTime);
  void broadcastGameController(const std::uint8_t* data, std::size_t size);
  void remove(int robot);  // an external robot that left: nothing more is sent to it

  void setTeamLoss(double loss) { options_.teamLoss = loss; }
  std::uint64_t lost() const { return lost_; }
  std::uint64_t delivered() const { return delivered_; }
  std::uint64_t overflowed() const;  // datagrams that found a full queue

 private:
  struct Robot {
    int team = 0;
    int player = 0;
    sim::SimBackend* backend = nullptr;  // null: external
    std::uint32_t address = 0;
    bool removed = false;
    std::array<hal::Datagram, 8> outbox{};
    std::size_t queued = 0;
    std::uint64_t overflowed = 0;
  };
  struct InFlight {
    double due = 0.0;
    int target = 0;
    hal::Datagram datagram;
  };
  void fromRobot(int from, std::uint16_t port, const std::uint8_t* data, std::size_t size, double now);
  void deliver(int target, const hal::Datagram& datagram, bool teamMessage);
  void receiveHub(double now);

  sim::Referee& referee_;
  MatchNetworkOptions options_;
  Rng rng_;
  std::vector<Robot> robots_;
  std::vector<InFlight> inFlight_;  // ring, fixed capacity
  std::size_t inFlightHead_ = 0;
  std::size_t inFlightCount_ = 0;
  std::array<int, 3> hubFds_{-1, -1, -1};  // team 1, team 2, return
  std::array<std::uint16_t, 3> hubPorts_{};
  int sendFd_ = -1;
  std::uint64_t lost_ = 0;
  std::uint64_t delivered_ = 0;
  std::uint64_t overflowed_ = 0;
};

}  // namespace trot::tools
