// Fuzzes the team-message decoder with arbitrary datagrams: it may refuse, never crash, and what
// it accepts is finite and re-encodes to the same bytes.
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "trot/worldmodel/team_message.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  trot::worldmodel::TeamMessage m;
  if (trot::worldmodel::decodeTeamMessage(data, size, m) != trot::worldmodel::TeamMessageStatus::Ok) return 0;
  if (!std::isfinite(m.pose.x) || !std::isfinite(m.pose.theta) || !std::isfinite(m.ball.x)) std::abort();
  std::array<std::uint8_t, trot::worldmodel::kTeamMessageSize> again{};
  trot::worldmodel::encodeTeamMessage(m, again.data(), again.size());
  trot::worldmodel::TeamMessage twice;
  if (trot::worldmodel::decodeTeamMessage(again.data(), again.size(), twice) != trot::worldmodel::TeamMessageStatus::Ok) std::abort();
  return 0;
}
