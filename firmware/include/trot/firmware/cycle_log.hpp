#pragma once
// The binary cycle log: a sequence of frames, each
//   u32 magic 'TRFR' | u32 payload size | u8 kind | payload | u32 CRC-32 of kind and payload
// written with one write() per frame from a buffer sized at start-up. A crash or SIGKILL leaves
// every complete frame readable. A write that fails (a full disk) is cut back to the last whole
// frame, so later frames follow it directly. The reader skips a torn or corrupt stretch to the
// next whole frame (by its magic and CRC) and says where the first one was. Format details:
// firmware/README.md.
#include <cstdint>
#include <string>
#include <vector>

namespace trot::firmware {

constexpr std::uint32_t kFrameMagic = 0x52465254;  // "TRFR" little-endian
constexpr std::uint32_t kLogFormatVersion = 2;     // 2: JointAngles carries targets and stiffness

enum class FrameKind : std::uint8_t { Header = 1, Cognition = 2, Stats = 3 };

class CycleLogWriter {
 public:
  CycleLogWriter() = default;
  ~CycleLogWriter();
  CycleLogWriter(const CycleLogWriter&) = delete;
  CycleLogWriter& operator=(const CycleLogWriter&) = delete;

  // Opens (truncates) the file and reserves the frame buffer. Returns false with error set.
  bool open(const std::string& path, std::size_t maxFrameBytes, std::string& error);
  bool isOpen() const { return fd_ >= 0; }
  // Frame assembly: begin, append payload bytes, finish. No allocation.
  std::uint8_t* begin(FrameKind kind);
  std::size_t capacity() const { return buffer_.size() - kHeaderBytes - kTrailerBytes; }
  bool finish(std::size_t payloadSize);
  void close();
  std::uint64_t framesWritten() const { return frames_; }
  std::uint64_t bytesWritten() const { return bytes_; }
  std::uint64_t failures() const { return failures_; }  // frames dropped: too large, or the write failed

  static constexpr std::size_t kHeaderBytes = 9;
  static constexpr std::size_t kTrailerBytes = 4;

 private:
  void dropFrame(int error);

  int fd_ = -1;
  std::vector<std::uint8_t> buffer_;
  bool dropping_ = false;           // the last write failed
  std::uint64_t droppedInRun_ = 0;  // frames dropped since writes last succeeded
  std::uint64_t cutFailures_ = 0;   // a torn frame could not be cut off
  std::uint64_t frames_ = 0;
  std::uint64_t bytes_ = 0;
  std::uint64_t failures_ = 0;
};

struct LogFrame {
  FrameKind kind = FrameKind::Header;
  std::size_t offset = 0;  // of the frame in the file
  const std::uint8_t* payload = nullptr;
  std::size_t size = 0;
};

struct LogContents {
  std::vector<std::uint8_t> bytes;
  std::vector<LogFrame> frames;
  bool complete = true;          // false: some bytes were not whole frames (a torn tail, a corrupt stretch)
  std::string stopReason;        // the first bad stretch, with its byte offset
  std::size_t skippedBytes = 0;  // bytes that were not whole frames
  std::size_t resyncs = 0;       // bad stretches after which a whole frame was found again
};

// Reads every complete frame. Throws std::runtime_error only when the file cannot be read.
LogContents readCycleLog(const std::string& path);
// The same over bytes already in memory (the fuzz target's way in).
LogContents parseCycleLog(std::vector<std::uint8_t> bytes);

// The header frame: who ran, with which build and configuration.
struct LogHeader {
  std::uint32_t version = 0;
  std::uint64_t seed = 0;
  std::int32_t team = 0;
  std::int32_t player = 0;
  std::string backend;
  std::string commit;
  std::string config;  // the whole effective configuration, as --dump-config prints it
};
// Throws std::runtime_error naming what is wrong: a truncated header or another format version.
LogHeader parseLogHeader(const LogFrame& frame);
// The first frame of `log` as its header; throws when `path`'s log has none.
LogHeader logHeaderOf(const LogContents& log, const std::string& path);

}  // namespace trot::firmware
