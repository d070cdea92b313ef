#include "trot/sim/ball_effects.hpp"

#include <array>

namespace trot::sim {
namespace {
// Contact steps are 5 ms motion steps; points and reaches from the ERS-7 outline (chest at
// x ~ 150 mm, front paws at x ~ 170 mm, y +-60 mm). Speeds are the papers' order of magnitude:
// a forward kick carries about 3 m, a head kick less.
constexpr std::array<BallEffect, 7> kTable = {{
    {"kick_forward", 20, 40, 0.0, 2500.0, 110.0, 190.0, 0.0},
    {"chest_kick", 10, 30, 0.0, 2000.0, 100.0, 170.0, 0.0},
    {"kick_left", 20, 40, 90.0, 1500.0, 110.0, 170.0, 60.0},
    {"kick_right", 20, 40, -90.0, 1500.0, 110.0, 170.0, -60.0},
    {"head_kick_left", 15, 35, 60.0, 1200.0, 120.0, 200.0, 40.0},
    {"head_kick_right", 15, 35, -60.0, 1200.0, 120.0, 200.0, -40.0},
    {"trap", 5, 60, 0.0, 0.0, 140.0, 180.0, 0.0},
}};
}  // namespace

const BallEffect* findBallEffect(std::string_view motion) {
  for (const auto& e : kTable)
    if (e.motion == motion) return &e;
  if (motion == "catch") return &kTable[6];
  return nullptr;
}

}  // namespace trot::sim
