#pragma once
// In-process network for robots that share one simulator: the real packet bytes, delivered
// through fixed queues instead of sockets, so that a lockstep match stays deterministic.
#include <array>
#include <cstdint>

#include "trot/hal/hal.hpp"

namespace trot::sim {

class MemoryNetwork;

// Where a robot's sent datagrams go (the match's router). Called from the robot's loop.
class PacketRouter {
 public:
  virtual ~PacketRouter() = default;
  virtual void route(int fromRobot, std::uint16_t port, const std::uint8_t* data, std::size_t size) = 0;
};

class MemoryNetwork final : public hal::Network {
 public:
  static constexpr std::size_t kCapacity = 32;
  MemoryNetwork(PacketRouter* router, int robot) : router_(router), robot_(robot) {}
  bool open(std::uint16_t, std::string&) override { return true; }
  bool receive(hal::Datagram& datagram) override;
  bool send(std::uint16_t port, const std::uint8_t* data, std::size_t size) override;
  // The match's router decides by port (the referee takes the return port): one address serves.
  bool sendTo(std::uint32_t /*address*/, std::uint16_t port, const std::uint8_t* data, std::size_t size) override {
    return send(port, data, size);
  }
  // Queues a datagram for this robot; false (and counted) when the queue is full.
  bool deliver(std::uint16_t port, const std::uint8_t* data, std::size_t size);
  std::uint64_t dropped() const { return dropped_; }

 private:
  PacketRouter* router_;
  int robot_;
  std::array<hal::Datagram, kCapacity> queue_{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace trot::sim
