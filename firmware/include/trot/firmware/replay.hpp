#pragma once
// Log replay as an ordinary run mode (B-Human's way): the same cognition code runs over the
// logged inputs, and every output is compared with the logged one, bit for bit.
#include <cstddef>
#include <cstdint>
#include <string>

namespace trot::firmware {

struct ReplayReport {
  std::uint64_t cycles = 0;        // cognition frames in the log
  std::uint64_t verified = 0;      // cycles whose outputs were compared
  std::uint64_t unverifiable = 0;  // cycles logged without their camera image
  std::uint64_t mismatches = 0;    // cycles with at least one differing output
  std::int64_t firstMismatchCycle = -1;
  std::string firstMismatch;  // representation name of the first difference
  bool logComplete = true;
  std::string stopReason;
  std::size_t skippedBytes = 0;  // bytes of the log that were not whole frames
  std::size_t resyncs = 0;
  std::string commit;  // the build that wrote the log
  std::uint64_t seed = 0;
  bool matches() const { return mismatches == 0 && verified > 0; }
};

// Throws std::runtime_error when the log cannot be read or has no valid header.
ReplayReport replayLog(const std::string& path);

}  // namespace trot::firmware
