#pragma once
#include <netinet/in.h>

#include <string>
#include <vector>

#include "trot/hal/hal.hpp"

namespace trot::hal {

// Real UDP sockets. Binds to loopback unless a bind address is configured; team messages go to
// the configured team address (a broadcast address on a robot network), return data to the
// GameController's own address.
class UdpNetwork final : public Network {
 public:
  explicit UdpNetwork(std::string bindAddress = "127.0.0.1", std::string sendAddress = "127.0.0.1");
  ~UdpNetwork() override;
  UdpNetwork(const UdpNetwork&) = delete;
  UdpNetwork& operator=(const UdpNetwork&) = delete;

  bool open(std::uint16_t port, std::string& error) override;
  bool receive(Datagram& datagram) override;
  bool send(std::uint16_t port, const std::uint8_t* data, std::size_t size) override;
  bool sendTo(std::uint32_t address, std::uint16_t port, const std::uint8_t* data, std::size_t size) override;
  // A socket filter (classic BPF on the IPv4 source address): the kernel drops the rest before
  // it takes room in the socket's buffer.
  void acceptOnlyFrom(std::uint16_t port, std::uint32_t source) override;

 private:
  bool sendToAddress(const sockaddr_in& address, const std::uint8_t* data, std::size_t size);

  struct Socket {
    int fd = -1;
    std::uint16_t port = 0;
  };
  std::string bindAddress_;
  std::string sendAddress_;
  std::vector<Socket> sockets_;
  int sendFd_ = -1;
  std::size_t nextSocket_ = 0;
};

// Drops everything it is given and never receives: the null backend's network.
class NullNetwork final : public Network {
 public:
  bool open(std::uint16_t, std::string&) override { return true; }
  bool receive(Datagram&) override { return false; }
  bool send(std::uint16_t, const std::uint8_t*, std::size_t) override { return true; }
  bool sendTo(std::uint32_t, std::uint16_t, const std::uint8_t*, std::size_t) override { return true; }
};

}  // namespace trot::hal
