#include "trot/hal/udp_network.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <linux/filter.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iterator>

namespace trot::hal {

UdpNetwork::UdpNetwork(std::string bindAddress, std::string sendAddress)
    : bindAddress_(std::move(bindAddress)), sendAddress_(std::move(sendAddress)) {}

UdpNetwork::~UdpNetwork() {
  for (const auto& socket : sockets_) ::close(socket.fd);
  if (sendFd_ >= 0) ::close(sendFd_);
}

bool UdpNetwork::open(std::uint16_t port, std::string& error) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    error = std::string("socket: ") + std::strerror(errno);
    return false;
  }
  const int yes = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEPORT, &yes, sizeof yes);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  if (::inet_pton(AF_INET, bindAddress_.c_str(), &address.sin_addr) != 1) {
    error = "invalid bind address '" + bindAddress_ + "'";
    ::close(fd);
    return false;
  }
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    error = "bind " + bindAddress_ + ":" + std::to_string(port) + ": " + std::strerror(errno);
    ::close(fd);
    return false;
  }
  sockets_.push_back({fd, port});
  return true;
}

bool UdpNetwork::receive(Datagram& datagram) {
  // Round-robin over ports so one chatty port cannot starve the others.
  for (std::size_t tried = 0; tried < sockets_.size(); ++tried) {
    const Socket& socket = sockets_[nextSocket_ % sockets_.size()];
    ++nextSocket_;
    sockaddr_in from{};
    socklen_t fromLength = sizeof from;
    const ssize_t n = ::recvfrom(socket.fd, datagram.data.data(), datagram.data.size(), MSG_TRUNC,
                                 reinterpret_cast<sockaddr*>(&from), &fromLength);
    if (n < 0) continue;
    datagram.truncated = n > static_cast<ssize_t>(datagram.data.size());
    datagram.size = static_cast<std::uint16_t>(std::min<ssize_t>(n, static_cast<ssize_t>(datagram.data.size())));
    datagram.port = socket.port;
    datagram.sourceAddress = ntohl(from.sin_addr.s_addr);
    return true;
  }
  return false;
}

void UdpNetwork::acceptOnlyFrom(std::uint16_t port, std::uint32_t source) {
  for (const Socket& socket : sockets_) {
    if (socket.port != port) continue;
    if (source == 0) {
      const int unused = 0;
      ::setsockopt(socket.fd, SOL_SOCKET, SO_DETACH_FILTER, &unused, sizeof unused);
      continue;
    }
    // The source address sits 12 bytes into the IPv4 header (SKF_NET_OFF: the network header);
    // a load takes it in host order.
    sock_filter code[] = {
        BPF_STMT(BPF_LD | BPF_W | BPF_ABS, static_cast<std::uint32_t>(SKF_NET_OFF + 12)),
        BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, source, 0, 1),
        BPF_STMT(BPF_RET | BPF_K, 0xFFFFFFFFU),
        BPF_STMT(BPF_RET | BPF_K, 0),
    };
    sock_fprog program{static_cast<unsigned short>(std::size(code)), code};
    ::setsockopt(socket.fd, SOL_SOCKET, SO_ATTACH_FILTER, &program, sizeof program);
  }
}

bool UdpNetwork::send(std::uint16_t port, const std::uint8_t* data, std::size_t size) {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  if (::inet_pton(AF_INET, sendAddress_.c_str(), &address.sin_addr) != 1) return false;
  return sendToAddress(address, data, size);
}

bool UdpNetwork::sendTo(std::uint32_t host, std::uint16_t port, const std::uint8_t* data, std::size_t size) {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  address.sin_addr.s_addr = htonl(host);
  return sendToAddress(address, data, size);
}

bool UdpNetwork::sendToAddress(const sockaddr_in& address, const std::uint8_t* data, std::size_t size) {
  if (sendFd_ < 0) {
    sendFd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (sendFd_ < 0) return false;
    const int yes = 1;
    ::setsockopt(sendFd_, SOL_SOCKET, SO_BROADCAST, &yes, sizeof yes);
    // Sent from the bound address, so that receivers (a hub, teammates) can tell robots apart
    // when several share one host on different loopback addresses.
    sockaddr_in local{};
    local.sin_family = AF_INET;
    if (::inet_pton(AF_INET, bindAddress_.c_str(), &local.sin_addr) == 1 && local.sin_addr.s_addr != htonl(INADDR_ANY))
      ::bind(sendFd_, reinterpret_cast<sockaddr*>(&local), sizeof local);
  }
  return ::sendto(sendFd_, data, size, 0, reinterpret_cast<const sockaddr*>(&address), sizeof address) ==
         static_cast<ssize_t>(size);
}

}  // namespace trot::hal
