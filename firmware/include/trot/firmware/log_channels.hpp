#pragma once
// Every representation the cycle log can carry, by name, with how to write it from a blackboard
// and read it back into one. Cognition logs its inputs and its outputs through these.
#include <span>
#include <string>
#include <string_view>

#include "trot/framework/blackboard.hpp"
#include "trot/framework/serialize.hpp"

namespace trot::firmware {

struct LogChannel {
  std::string_view name;
  RepresentationId id;
  void (*write)(const Blackboard&, ByteWriter&);
  void (*read)(ByteReader&, Blackboard&);
  // The section's bytes as a JSON object text, field by field (`trot log show`; allocates).
  std::string (*json)(ByteReader&);
};

std::span<const LogChannel> logChannels();
const LogChannel* findLogChannel(std::string_view name);

}  // namespace trot::firmware
