#pragma once
// What one behaviour tick asks for. Filled by the Lua bindings, read by the LuaBehavior module
// and by `trot behave`. Fixed capacity throughout: a tick must not allocate on the C++ heap.
#include <array>
#include <bitset>
#include <cstdint>
#include <string_view>

#include "trot/framework/fixed_vector.hpp"
#include "trot/representations/behavior.hpp"
#include "trot/representations/motion.hpp"

namespace trot::behaviors {

struct TextLine {
  std::array<char, 160> text{};
  std::uint16_t length = 0;
  std::uint8_t level = 0;  // for log lines: 0 info, 1 warn, 2 error
  std::string_view view() const { return {text.data(), length}; }
  void assign(std::string_view s);
};

struct Requests {
  MotionKind kind = MotionKind::Stand;
  Pose2 walk;  // mm/s, mm/s, rad/s in the robot frame
  bool walkTo = false;  // the walk came from a walk-to-pose request
  Pose2 walkTarget;     // team frame, as the script asked, for walkTo
  MotionName motion{};
  HeadRequest head;
  bool motionSet = false;  // a walk, stand or motion was asked for this tick
  bool headSet = false;
  TeamMessageFields team;  // kickTarget in the team frame, as the script set it
  bool teamSet = false;
  LedRequest leds;
  std::bitset<kLedCount> ledSet;
  FixedVector<TextLine, 16> output;  // print()
  FixedVector<TextLine, 8> logs;     // trot.log/warn/error
  std::uint32_t droppedLines = 0;

  // Clears the per-tick requests; team fields persist (a script sets them when they change).
  void beginTick();
};

}  // namespace trot::behaviors
