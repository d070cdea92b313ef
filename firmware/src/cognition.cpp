#include "trot/firmware/cognition.hpp"

#include <cstring>

#include "trot/representations/frame.hpp"
#include "trot/representations/motion.hpp"

namespace trot::firmware {

Cognition::Cognition(const ModuleEnvironment& env)
    : pipeline_("cognition", makeCognitionModules(env), cognitionInputs(),
                env.config.getInt("cognition.budget_us") * hal::kNsPerUs) {
  const Declarations inputs = cognitionInputs();
  for (const auto& channel : logChannels()) {
    if (inputs.writeSet().test(channel.id)) inputs_.push_back(&channel);
  }
  // Outputs: every loggable representation some module writes, found after the pipeline exists.
  pipeline_.start();
  for (const auto& channel : logChannels()) {
    if (!inputs.writeSet().test(channel.id) && pipeline_.blackboard().has(channel.id)) outputs_.push_back(&channel);
  }
}

void Cognition::stampRequest(std::uint64_t sequence, hal::TimeNs now) {
  auto& request = blackboard().get<MotionRequest>();
  request.sequence = sequence;
  request.timestamp = now;
}

namespace {
void writeSection(ByteWriter& out, const LogChannel& channel, const Blackboard& blackboard) {
  const auto nameLength = static_cast<std::uint8_t>(channel.name.size());
  writeValue(out, nameLength);
  out.raw(channel.name.data(), nameLength);
  // Reserve the size, write the body, then patch the size in place.
  const std::size_t sizeAt = out.size();
  std::uint32_t size = 0;
  writeValue(out, size);
  const std::size_t bodyAt = out.size();
  channel.write(blackboard, out);
  size = static_cast<std::uint32_t>(out.size() - bodyAt);
  out.patch(sizeAt, &size, sizeof size);
}
}  // namespace

std::size_t Cognition::encodeCycle(std::uint64_t cycle, bool withImage, std::uint8_t* buffer, std::size_t capacity) const {
  ByteWriter out(buffer, capacity);
  writeValue(out, cycle);
  auto& blackboard = const_cast<Pipeline&>(pipeline_).blackboard();
  const RepresentationId imageId = representationId<CameraImage>();
  for (const LogChannel* channel : inputs_) {
    if (channel->id == imageId && !withImage) continue;
    writeSection(out, *channel, blackboard);
  }
  for (const LogChannel* channel : outputs_) writeSection(out, *channel, blackboard);
  return out.failed() ? 0 : out.size();
}

bool decodeCycle(const std::uint8_t* payload, std::size_t size, DecodedCycle& out) {
  ByteReader in(payload, size);
  out.sections.clear();
  readValue(in, out.cycle);
  while (!in.failed() && in.remaining() > 0) {
    std::uint8_t nameLength = 0;
    readValue(in, nameLength);
    const std::uint8_t* name = in.take(nameLength);
    std::uint32_t sectionSize = 0;
    readValue(in, sectionSize);
    const std::uint8_t* data = in.take(sectionSize);
    if (in.failed()) return false;
    out.sections.push_back({std::string_view(reinterpret_cast<const char*>(name), nameLength), data, sectionSize});
  }
  return !in.failed();
}

}  // namespace trot::firmware
