#pragma once
// One end of a bridge connection (protocol in trot/protocol/bridge.hpp): a stream socket, Unix
// or TCP on loopback, carrying whole frames. Both directions have deadlines, so a peer that
// stops reading or writing is noticed instead of hanging the caller. Buffers are allocated once
// in the constructor; sending and receiving never allocate.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "trot/protocol/bridge.hpp"

namespace trot::hal::bridge {

// "unix:/path/to/socket", "tcp:127.0.0.1:7000" or "127.0.0.1:7000".
struct Address {
  bool unixSocket = false;
  std::string path;  // unix
  std::string host;  // tcp, numeric IPv4
  std::uint16_t port = 0;
  std::string text;  // as given, for messages
};
bool parseAddress(std::string_view text, Address& out, std::string& error);

// Listening socket; unlinks a stale Unix socket file first. Returns -1 and fills error.
int listenOn(const Address& address, std::string& error);
// Waits up to timeoutMs for a connection. Returns the connected fd, or -1 (error empty on timeout).
int acceptOne(int listenFd, int timeoutMs, std::string& error);
// Connects, retrying until timeoutMs has passed (the daemon may start after the firmware).
int connectTo(const Address& address, int timeoutMs, std::string& error);

class Link {
 public:
  enum class Status : std::uint8_t { Ok, Timeout, Closed, BadFrame, IoError };

  explicit Link(int fd);  // takes ownership; the socket is made non-blocking
  ~Link();
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;

  // Build a payload in sendPayload(), then send it as one frame of `kind`.
  std::uint8_t* sendPayload() { return sendBuffer_.data() + protocol::bridge::kHeaderSize; }
  Status send(protocol::bridge::Kind kind, std::uint32_t sequence, std::size_t payloadSize, int timeoutMs);

  // Receives one whole frame. On Ok, header() and payload() describe it until the next call.
  Status receive(int timeoutMs);
  const protocol::bridge::Header& header() const { return header_; }
  const std::uint8_t* payload() const { return receiveBuffer_.data() + protocol::bridge::kHeaderSize; }
  // Why the last BadFrame or IoError happened.
  const std::string& lastError() const { return lastError_; }

  bool open() const { return fd_ >= 0; }
  void close();
  int fd() const { return fd_; }
  std::uint64_t framesSent() const { return framesSent_; }
  std::uint64_t framesReceived() const { return framesReceived_; }
  std::uint64_t badFrames() const { return badFrames_; }

 private:
  Status readExact(std::uint8_t* into, std::size_t size, std::int64_t deadlineNs);

  int fd_;
  std::vector<std::uint8_t> sendBuffer_;
  std::vector<std::uint8_t> receiveBuffer_;
  protocol::bridge::Header header_{};
  std::string lastError_;
  std::uint64_t framesSent_ = 0;
  std::uint64_t framesReceived_ = 0;
  std::uint64_t badFrames_ = 0;
};

std::string_view statusName(Link::Status status);

}  // namespace trot::hal::bridge
