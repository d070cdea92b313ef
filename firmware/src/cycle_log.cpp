#include "trot/firmware/cycle_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "trot/framework/serialize.hpp"
#include "trot/util/crc32.hpp"

namespace trot::firmware {

CycleLogWriter::~CycleLogWriter() { close(); }

bool CycleLogWriter::open(const std::string& path, std::size_t maxFrameBytes, std::string& error) {
  close();
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    error = path + ": cannot open log for writing: " + std::strerror(errno);
    return false;
  }
  buffer_.assign(maxFrameBytes + kHeaderBytes + kTrailerBytes, 0);
  return true;
}

std::uint8_t* CycleLogWriter::begin(FrameKind kind) {
  buffer_[8] = static_cast<std::uint8_t>(kind);
  return buffer_.data() + kHeaderBytes;
}

bool CycleLogWriter::finish(std::size_t payloadSize) {
  if (fd_ < 0) return false;
  if (payloadSize > capacity()) {
    ++failures_;
    return false;
  }
  const auto size32 = static_cast<std::uint32_t>(payloadSize);
  std::memcpy(buffer_.data(), &kFrameMagic, 4);
  std::memcpy(buffer_.data() + 4, &size32, 4);
  const std::uint32_t crc = crc32(buffer_.data() + 8, payloadSize + 1);
  std::memcpy(buffer_.data() + kHeaderBytes + payloadSize, &crc, 4);
  const std::size_t total = kHeaderBytes + payloadSize + kTrailerBytes;
  std::size_t done = 0;
  while (done < total) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, total - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ++failures_;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  ++frames_;
  bytes_ += total;
  return true;
}

void CycleLogWriter::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

LogContents readCycleLog(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open log");
  LogContents log;
  log.bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  const auto& b = log.bytes;
  std::size_t offset = 0;
  while (offset < b.size()) {
    if (b.size() - offset < CycleLogWriter::kHeaderBytes + CycleLogWriter::kTrailerBytes) {
      log.complete = false;
      log.stopReason = "torn frame header at byte " + std::to_string(offset);
      break;
    }
    std::uint32_t magic = 0;
    std::uint32_t size = 0;
    std::memcpy(&magic, b.data() + offset, 4);
    std::memcpy(&size, b.data() + offset + 4, 4);
    if (magic != kFrameMagic) {
      log.complete = false;
      log.stopReason = "bad frame magic at byte " + std::to_string(offset);
      break;
    }
    const std::size_t total = CycleLogWriter::kHeaderBytes + std::size_t{size} + CycleLogWriter::kTrailerBytes;
    if (b.size() - offset < total) {
      log.complete = false;
      log.stopReason = "torn frame at byte " + std::to_string(offset) + " (" + std::to_string(total) + " bytes declared, " +
                       std::to_string(b.size() - offset) + " present)";
      break;
    }
    std::uint32_t crc = 0;
    std::memcpy(&crc, b.data() + offset + CycleLogWriter::kHeaderBytes + size, 4);
    if (crc32(b.data() + offset + 8, std::size_t{size} + 1) != crc) {
      log.complete = false;
      log.stopReason = "CRC mismatch in frame at byte " + std::to_string(offset);
      break;
    }
    LogFrame frame;
    frame.kind = static_cast<FrameKind>(b[offset + 8]);
    frame.offset = offset;
    frame.payload = b.data() + offset + CycleLogWriter::kHeaderBytes;
    frame.size = size;
    log.frames.push_back(frame);
    offset += total;
  }
  return log;
}

LogHeader parseLogHeader(const LogFrame& frame) {
  ByteReader in(frame.payload, frame.size);
  LogHeader h;
  readValue(in, h.version);
  readValue(in, h.seed);
  readValue(in, h.team);
  readValue(in, h.player);
  auto readString = [&](std::string& s) {
    std::uint32_t n = 0;
    readValue(in, n);
    const std::uint8_t* data = in.take(n);
    if (data != nullptr) s.assign(reinterpret_cast<const char*>(data), n);
  };
  readString(h.backend);
  readString(h.commit);
  readString(h.config);
  if (in.failed()) throw std::runtime_error("log header is truncated");
  if (h.version != kLogFormatVersion)
    throw std::runtime_error("log format version " + std::to_string(h.version) + ", this build reads " +
                             std::to_string(kLogFormatVersion));
  return h;
}

LogHeader logHeaderOf(const LogContents& log, const std::string& path) {
  if (log.frames.empty() || log.frames.front().kind != FrameKind::Header)
    throw std::runtime_error(path + ": no log header" + (log.stopReason.empty() ? "" : " (" + log.stopReason + ")"));
  return parseLogHeader(log.frames.front());
}

}  // namespace trot::firmware
