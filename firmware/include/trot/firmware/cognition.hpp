#pragma once
// The cognition pipeline and its logging, shared by the live loop and by replay so that a log
// replays through exactly the code that wrote it.
#include <memory>
#include <string>
#include <vector>

#include "trot/firmware/log_channels.hpp"
#include "trot/firmware/module_setup.hpp"
#include "trot/framework/pipeline.hpp"

namespace trot::firmware {

class Cognition {
 public:
  // Builds and starts the pipeline: after this, cycles allocate nothing.
  explicit Cognition(const ModuleEnvironment& environment);
  Blackboard& blackboard() { return pipeline_.blackboard(); }
  Pipeline& pipeline() { return pipeline_; }
  void run(hal::TimeNs costStart, const hal::Clock& clock) { pipeline_.run(costStart, clock); }
  // After run(): numbers the motion request, so motion's watchdog can tell fresh from stale.
  // Live runs and replay stamp the same way, so replayed outputs match bit for bit.
  void stampRequest(std::uint64_t sequence, hal::TimeNs now);

  // One cognition frame payload: cycle number, then (name, size, bytes) sections for every
  // input (the camera image only when `withImage`) and every output.
  std::size_t encodeCycle(std::uint64_t cycle, bool withImage, std::uint8_t* buffer, std::size_t capacity) const;

  const std::vector<const LogChannel*>& inputChannels() const { return inputs_; }
  const std::vector<const LogChannel*>& outputChannels() const { return outputs_; }

 private:
  Pipeline pipeline_;
  std::vector<const LogChannel*> inputs_;
  std::vector<const LogChannel*> outputs_;
};

// A decoded section of a cognition frame.
struct LogSection {
  std::string_view name;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};
struct DecodedCycle {
  std::uint64_t cycle = 0;
  std::vector<LogSection> sections;
};
bool decodeCycle(const std::uint8_t* payload, std::size_t size, DecodedCycle& out);

}  // namespace trot::firmware
