#include "trot/hal/bridge_link.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include "trot/hal/monotonic_clock.hpp"

namespace trot::hal::bridge {
namespace pb = protocol::bridge;
namespace {

int remainingMs(std::int64_t deadlineNs) {
  const std::int64_t left = deadlineNs - monotonicNs();
  if (left <= 0) return 0;
  return static_cast<int>((left + 999'999) / 1'000'000);
}

std::string errnoText(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

// Fills a sockaddr for the address; returns its length, 0 on error.
socklen_t makeSockaddr(const Address& address, sockaddr_storage& storage, std::string& error) {
  std::memset(&storage, 0, sizeof storage);
  if (address.unixSocket) {
    auto* un = reinterpret_cast<sockaddr_un*>(&storage);
    un->sun_family = AF_UNIX;
    if (address.path.size() >= sizeof un->sun_path) {
      error = "unix socket path too long (" + std::to_string(address.path.size()) + " bytes, at most " +
              std::to_string(sizeof un->sun_path - 1) + "): " + address.path;
      return 0;
    }
    std::memcpy(un->sun_path, address.path.c_str(), address.path.size() + 1);
    return sizeof(sockaddr_un);
  }
  auto* in = reinterpret_cast<sockaddr_in*>(&storage);
  in->sin_family = AF_INET;
  in->sin_port = htons(address.port);
  if (::inet_pton(AF_INET, address.host.c_str(), &in->sin_addr) != 1) {
    error = "invalid IPv4 address '" + address.host + "' in '" + address.text + "'";
    return 0;
  }
  return sizeof(sockaddr_in);
}

int makeSocket(const Address& address) {
  return ::socket(address.unixSocket ? AF_UNIX : AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
}

void tuneStream(int fd) {
  const int yes = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);  // fails harmlessly on Unix sockets
  const int flags = ::fcntl(fd, F_GETFL, 0);
  ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
}
}  // namespace

bool parseAddress(std::string_view text, Address& out, std::string& error) {
  out = Address{};
  out.text = std::string(text);
  if (text.starts_with("unix:")) {
    out.unixSocket = true;
    out.path = std::string(text.substr(5));
    if (out.path.empty()) {
      error = "bridge address '" + out.text + "': empty unix socket path";
      return false;
    }
    return true;
  }
  std::string_view rest = text.starts_with("tcp:") ? text.substr(4) : text;
  const auto colon = rest.rfind(':');
  if (colon == std::string_view::npos || colon == 0 || colon + 1 == rest.size()) {
    error = "bridge address '" + out.text + "': expected unix:PATH, tcp:HOST:PORT or HOST:PORT";
    return false;
  }
  out.host = std::string(rest.substr(0, colon));
  int port = 0;
  for (char c : rest.substr(colon + 1)) {
    if (c < '0' || c > '9' || port > 65535) {
      error = "bridge address '" + out.text + "': port must be a number in 1..65535";
      return false;
    }
    port = port * 10 + (c - '0');
  }
  if (port < 1 || port > 65535) {
    error = "bridge address '" + out.text + "': port must be in 1..65535";
    return false;
  }
  out.port = static_cast<std::uint16_t>(port);
  sockaddr_storage storage{};
  return makeSockaddr(out, storage, error) != 0;
}

int listenOn(const Address& address, std::string& error) {
  sockaddr_storage storage{};
  const socklen_t length = makeSockaddr(address, storage, error);
  if (length == 0) return -1;
  const int fd = makeSocket(address);
  if (fd < 0) {
    error = errnoText("socket");
    return -1;
  }
  if (address.unixSocket) {
    ::unlink(address.path.c_str());
  } else {
    const int yes = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  }
  if (::bind(fd, reinterpret_cast<sockaddr*>(&storage), length) != 0 || ::listen(fd, 16) != 0) {
    error = "listen on " + address.text + ": " + std::strerror(errno);
    ::close(fd);
    return -1;
  }
  return fd;
}

int acceptOne(int listenFd, int timeoutMs, std::string& error) {
  pollfd p{listenFd, POLLIN, 0};
  const int ready = ::poll(&p, 1, timeoutMs);
  if (ready < 0) {
    error = errnoText("poll");
    return -1;
  }
  if (ready == 0) return -1;
  const int fd = ::accept4(listenFd, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd < 0) error = errnoText("accept");
  return fd;
}

int connectTo(const Address& address, int timeoutMs, std::string& error) {
  sockaddr_storage storage{};
  const socklen_t length = makeSockaddr(address, storage, error);
  if (length == 0) return -1;
  const std::int64_t deadline = monotonicNs() + static_cast<std::int64_t>(timeoutMs) * 1'000'000;
  for (;;) {
    const int fd = makeSocket(address);
    if (fd < 0) {
      error = errnoText("socket");
      return -1;
    }
    if (::connect(fd, reinterpret_cast<sockaddr*>(&storage), length) == 0) return fd;
    const int why = errno;
    ::close(fd);
    if (monotonicNs() >= deadline) {
      error = "cannot connect to bridge daemon at " + address.text + " within " + std::to_string(timeoutMs) +
              " ms: " + std::strerror(why);
      return -1;
    }
    timespec pause{0, 50'000'000};
    nanosleep(&pause, nullptr);
  }
}

Link::Link(int fd) : fd_(fd), sendBuffer_(pb::kMaxFrameSize), receiveBuffer_(pb::kMaxFrameSize) {
  if (fd_ >= 0) tuneStream(fd_);
}

Link::~Link() { close(); }

void Link::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Link::Status Link::send(pb::Kind kind, std::uint32_t sequence, std::size_t payloadSize, int timeoutMs) {
  if (fd_ < 0) return Status::Closed;
  const std::size_t size = pb::seal(sendBuffer_.data(), kind, sequence, payloadSize);
  const std::int64_t deadline = monotonicNs() + static_cast<std::int64_t>(timeoutMs) * 1'000'000;
  std::size_t sent = 0;
  while (sent < size) {
    const ssize_t n = ::send(fd_, sendBuffer_.data() + sent, size - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd_, POLLOUT, 0};
      const int wait = remainingMs(deadline);
      if (wait == 0 || ::poll(&p, 1, wait) == 0) return Status::Timeout;
      continue;
    }
    if (n < 0 && (errno == EPIPE || errno == ECONNRESET)) return Status::Closed;
    lastError_ = errnoText("send");
    return Status::IoError;
  }
  ++framesSent_;
  return Status::Ok;
}

Link::Status Link::readExact(std::uint8_t* into, std::size_t size, std::int64_t deadlineNs) {
  std::size_t got = 0;
  while (got < size) {
    const ssize_t n = ::recv(fd_, into + got, size - got, 0);
    if (n > 0) {
      got += static_cast<std::size_t>(n);
      continue;
    }
    if (n == 0) return Status::Closed;
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      pollfd p{fd_, POLLIN, 0};
      const int wait = remainingMs(deadlineNs);
      if (wait == 0 || ::poll(&p, 1, wait) == 0) return Status::Timeout;
      continue;
    }
    if (errno == ECONNRESET) return Status::Closed;
    lastError_ = errnoText("recv");
    return Status::IoError;
  }
  return Status::Ok;
}

Link::Status Link::receive(int timeoutMs) {
  if (fd_ < 0) return Status::Closed;
  const std::int64_t deadline = monotonicNs() + static_cast<std::int64_t>(timeoutMs) * 1'000'000;
  Status s = readExact(receiveBuffer_.data(), pb::kHeaderSize, deadline);
  if (s != Status::Ok) return s;
  const pb::ParseResult header = pb::decodeHeader(receiveBuffer_.data(), pb::kHeaderSize, header_);
  if (!header.ok()) {
    ++badFrames_;
    lastError_ = "bad frame header: " + header.message();
    return Status::BadFrame;
  }
  const std::size_t rest = header_.payloadSize + pb::kCrcSize;
  // Once the header is in, the rest of the frame is already on its way: give it a short grace
  // beyond the caller's deadline so a frame is never cut in half by the timeout.
  s = readExact(receiveBuffer_.data() + pb::kHeaderSize, rest, std::max(deadline, monotonicNs() + 1'000'000'000));
  if (s == Status::Timeout) {
    lastError_ = std::string(pb::kindName(header_.kind)) + " frame " + std::to_string(header_.sequence) +
                 " cut off: the rest did not arrive within 1 s of its header";
    return Status::IoError;
  }
  if (s != Status::Ok) return s;
  const pb::ParseResult crc = pb::checkCrc(receiveBuffer_.data(), pb::kHeaderSize + rest);
  if (!crc.ok()) {
    ++badFrames_;
    lastError_ = std::string("bad ") + std::string(pb::kindName(header_.kind)) + " frame " +
                 std::to_string(header_.sequence) + ": " + crc.message();
    return Status::BadFrame;
  }
  ++framesReceived_;
  return Status::Ok;
}

std::string_view statusName(Link::Status status) {
  switch (status) {
    case Link::Status::Ok: return "ok";
    case Link::Status::Timeout: return "timeout";
    case Link::Status::Closed: return "connection closed";
    case Link::Status::BadFrame: return "bad frame";
    case Link::Status::IoError: return "i/o error";
  }
  return "unknown";
}

}  // namespace trot::hal::bridge
