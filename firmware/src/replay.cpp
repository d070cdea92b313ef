#include "trot/firmware/replay.hpp"

#include <cstring>
#include <stdexcept>
#include <vector>

#include "trot/firmware/cognition.hpp"
#include "trot/firmware/config_schema.hpp"
#include "trot/firmware/cycle_log.hpp"
#include "trot/framework/serialize.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"

namespace trot::firmware {
namespace {

// Replay measures nothing: stage timing reads this clock, which stands still.
class StillClock final : public hal::Clock {
 public:
  hal::TimeNs now() const override { return 0; }
  hal::TimeNs costNow() const override { return 0; }
};

}  // namespace

ReplayReport replayLog(const std::string& path) {
  const LogContents log = readCycleLog(path);
  const LogHeader header = logHeaderOf(log, path);
  ReplayReport report;
  report.logComplete = log.complete;
  report.stopReason = log.stopReason;
  report.skippedBytes = log.skippedBytes;
  report.resyncs = log.resyncs;
  report.commit = header.commit;
  report.seed = header.seed;

  const ConfigSchema schema = makeConfigSchema();
  Config config(schema);
  config.applyYaml(header.config, path + " (config in header)");
  const ModuleEnvironment env{config, header.seed, header.team, header.player, ""};
  Cognition cognition(env);
  Blackboard& bb = cognition.blackboard();
  auto& identity = bb.get<RobotIdentity>();
  identity.team = static_cast<std::uint8_t>(header.team);
  identity.player = static_cast<std::uint8_t>(header.player);
  StillClock clock;
  std::vector<std::uint8_t> encoded(4 * 1024 * 1024);
  DecodedCycle logged;
  DecodedCycle replayed;
  std::uint64_t sequence = 0;

  for (const LogFrame& frame : log.frames) {
    if (frame.kind != FrameKind::Cognition) continue;
    ++report.cycles;
    if (!decodeCycle(frame.payload, frame.size, logged))
      throw std::runtime_error(path + ": undecodable cognition frame at byte " + std::to_string(frame.offset));
    bool hasImage = false;
    bb.get<CameraImage>() = {};
    for (const auto& section : logged.sections) {
      for (const LogChannel* channel : cognition.inputChannels()) {
        if (channel->name != section.name) continue;
        ByteReader in(section.data, section.size);
        channel->read(in, bb);
        if (channel->id == representationId<CameraImage>()) hasImage = true;
      }
    }
    cognition.run(0, clock);
    cognition.stampRequest(++sequence, bb.get<FrameInfo>().time);
    if (!hasImage) {
      ++report.unverifiable;
      continue;
    }
    const std::size_t size = cognition.encodeCycle(logged.cycle, true, encoded.data(), encoded.size());
    decodeCycle(encoded.data(), size, replayed);
    bool same = true;
    std::string differing;
    for (const auto& mine : replayed.sections) {
      bool isOutput = false;
      for (const LogChannel* channel : cognition.outputChannels()) isOutput = isOutput || channel->name == mine.name;
      if (!isOutput) continue;
      const LogSection* theirs = nullptr;
      for (const auto& s : logged.sections)
        if (s.name == mine.name) theirs = &s;
      if (theirs == nullptr || theirs->size != mine.size || std::memcmp(theirs->data, mine.data, mine.size) != 0) {
        same = false;
        if (differing.empty()) differing = std::string(mine.name);
      }
    }
    ++report.verified;
    if (!same) {
      ++report.mismatches;
      if (report.firstMismatchCycle < 0) {
        report.firstMismatchCycle = static_cast<std::int64_t>(logged.cycle);
        report.firstMismatch = differing;
      }
    }
  }
  return report;
}

}  // namespace trot::firmware
