// Fuzzes the cycle log reader, the header parser and the cycle decoder with arbitrary bytes:
// a log may be refused or skipped over, never crash, and every frame returned is whole.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "trot/firmware/cognition.hpp"
#include "trot/firmware/cycle_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fw = trot::firmware;
  const fw::LogContents log = fw::parseCycleLog(std::vector<std::uint8_t>(data, data + size));
  std::size_t covered = log.skippedBytes;
  fw::DecodedCycle cycle;
  for (const fw::LogFrame& frame : log.frames) {
    covered += fw::CycleLogWriter::kHeaderBytes + frame.size + fw::CycleLogWriter::kTrailerBytes;
    if (frame.offset + frame.size > size) std::abort();
    if (frame.kind == fw::FrameKind::Header) {
      try {
        (void)fw::parseLogHeader(frame);
      } catch (const std::runtime_error&) {
      }
    } else if (frame.kind == fw::FrameKind::Cognition) {
      (void)fw::decodeCycle(frame.payload, frame.size, cycle);
    }
  }
  // Every byte is either in a whole frame or counted as skipped.
  if (covered != size) std::abort();
  if (log.complete != (log.skippedBytes == 0)) std::abort();
  return 0;
}
