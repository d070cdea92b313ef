#include "trot/firmware/cycle_log.hpp"

#include <fcntl.h>
#include <spdlog/spdlog.h>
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
      dropFrame(n < 0 ? errno : ENOSPC);
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  if (dropping_) {
    spdlog::info("cycle log: writing again, after {} dropped frames", droppedInRun_);
    dropping_ = false;
  }
  ++frames_;
  bytes_ += total;
  return true;
}

// A full disk (or any failed write): the torn piece is cut off, so the log stays a sequence of
// whole frames, and the next frame is tried again in its place. Said once per run of failures.
void CycleLogWriter::dropFrame(int error) {
  ++failures_;
  if (::ftruncate(fd_, static_cast<off_t>(bytes_)) != 0 || ::lseek(fd_, static_cast<off_t>(bytes_), SEEK_SET) < 0)
    ++cutFailures_;
  if (!dropping_) {
    spdlog::warn(
        "cycle log: writing failed ({}); frames are dropped until writes succeed again, the log keeps its "
        "{} whole frames",
        std::strerror(error), frames_);
    dropping_ = true;
    droppedInRun_ = 0;
  }
  ++droppedInRun_;
}

void CycleLogWriter::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

namespace {

// Why the bytes at `offset` are not a whole frame, or empty when they are one.
std::string frameProblem(const std::vector<std::uint8_t>& b, std::size_t offset, std::uint32_t& size) {
  if (b.size() - offset < CycleLogWriter::kHeaderBytes + CycleLogWriter::kTrailerBytes)
    return "torn frame header at byte " + std::to_string(offset);
  std::uint32_t magic = 0;
  std::memcpy(&magic, b.data() + offset, 4);
  std::memcpy(&size, b.data() + offset + 4, 4);
  if (magic != kFrameMagic) return "bad frame magic at byte " + std::to_string(offset);
  const std::size_t total = CycleLogWriter::kHeaderBytes + std::size_t{size} + CycleLogWriter::kTrailerBytes;
  if (b.size() - offset < total)
    return "torn frame at byte " + std::to_string(offset) + " (" + std::to_string(total) + " bytes declared, " +
           std::to_string(b.size() - offset) + " present)";
  std::uint32_t crc = 0;
  std::memcpy(&crc, b.data() + offset + CycleLogWriter::kHeaderBytes + size, 4);
  if (crc32(b.data() + offset + 8, std::size_t{size} + 1) != crc)
    return "CRC mismatch in frame at byte " + std::to_string(offset);
  return {};
}

// The next offset after `from` where a whole frame starts, or the file's size.
std::size_t resync(const std::vector<std::uint8_t>& b, std::size_t from) {
  std::uint8_t magic[4];
  std::memcpy(magic, &kFrameMagic, 4);
  for (std::size_t o = from; o + 4 <= b.size(); ++o) {
    if (std::memcmp(b.data() + o, magic, 4) != 0) continue;
    std::uint32_t size = 0;
    if (frameProblem(b, o, size).empty()) return o;
  }
  return b.size();
}

}  // namespace

LogContents readCycleLog(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open log");
  return parseCycleLog(std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
}

LogContents parseCycleLog(std::vector<std::uint8_t> bytes) {
  LogContents log;
  log.bytes = std::move(bytes);
  const auto& b = log.bytes;
  std::size_t offset = 0;
  while (offset < b.size()) {
    std::uint32_t size = 0;
    const std::string problem = frameProblem(b, offset, size);
    if (!problem.empty()) {
      // A bad stretch: said once (the first), skipped to the next whole frame if there is one.
      if (log.complete) log.stopReason = problem;
      log.complete = false;
      const std::size_t next = resync(b, offset + 1);
      log.skippedBytes += next - offset;
      if (next < b.size()) ++log.resyncs;
      offset = next;
      continue;
    }
    LogFrame frame;
    frame.kind = static_cast<FrameKind>(b[offset + 8]);
    frame.offset = offset;
    frame.payload = b.data() + offset + CycleLogWriter::kHeaderBytes;
    frame.size = size;
    log.frames.push_back(frame);
    offset += CycleLogWriter::kHeaderBytes + std::size_t{size} + CycleLogWriter::kTrailerBytes;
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
