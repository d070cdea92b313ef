#pragma once
// The trap in play: the learner a robot decides with in matches (greedy, no learning), its
// weights loaded once at start-up, and the settings the receive skill (behaviors/lua/skills/
// receive.lua) reads through trot.trap.*. A weights file that is refused leaves the robot with
// the hand-timed trap: trot.trap.timing() then says "hand" and trot.trap.decide returns nil.
#include <memory>
#include <string>

#include "trot/behaviors/trap_learner.hpp"
#include "trot/framework/parameters.hpp"

namespace trot::behaviors {

inline constexpr char kDefaultTrapWeights[] = "trap/trained.weights";

// docs/parameters.md#behavior
#define TROT_TRAP_PLAY_PARAMETERS(P)                                                                             \
  P(param::DataFile<kDefaultTrapWeights>, weightsPath, "behavior.trap.weights", "", (), "",                      \
    "trap learner weights loaded at start-up (empty: trap/trained.weights in the data folder); a refused file "  \
    "leaves the hand-timed trap")                                                                                \
  P(param::Text, timing, "behavior.trap.timing", "learned", ("learned", "hand"), "",                             \
    "when the receive skill starts the trap: the learner's greedy decision every 40 ms, or hand-timed (the "     \
    "ball's time to arrival under behavior.trap.catch_time_s)")                                                  \
  P(param::Bool, inPlay, "behavior.trap.in_play", false, (), "",                                                 \
    "the team's players receive a ball rolling at them with the receive skill (false: the team never traps)")    \
  P(param::Double, catchTimeS, "behavior.trap.catch_time_s", 0.2, (0.0, 1.0), "s",                               \
    "hand-timed trap: start it when the ball is due in less than this (the trap's contact phase is 0.12-0.3 s)") \
  P(param::Double, heldMm, "behavior.trap.held_mm", 60.0, (10.0, 300.0), "mm",                                   \
    "after the pre-judgment motion the ball is held when the chest PSD reads at most this")                      \
  P(param::Double, arrivalSpeedMmS, "behavior.trap.arrival_speed_mm_s", 300.0, (0.0, 5000.0), "mm/s",            \
    "a ball rolling at the robot faster than this is worth receiving")                                           \
  P(param::Int, tilings, "behavior.trap.tilings", 32, (1, 64), "",                                               \
    "the learner's tilings (ch. 4.4: 32); the weights file must have been trained with the same coding")         \
  P(param::UInt32, memory, "behavior.trap.memory", 5000, (16, 16777216), "",                                     \
    "the learner's hashed tiles, both actions together (ch. 4.4: about 5,000)")                                  \
  P(param::Double, xTileMm, "behavior.trap.x_tile_mm", 20.0, (1.0, 2000.0), "mm",                                \
    "tile width in the ball's distance x (0-2000 mm; ch. 4.4: 20 mm)")                                           \
  P(param::Double, dxTileMm, "behavior.trap.dx_tile_mm", 50.0, (1.0, 400.0), "mm",                               \
    "tile width in the distance's change per 40 ms dx (-200-200 mm; ch. 4.4: 50 mm)")

struct TrapPlaySettings {
  TROT_PARAMETERS(TrapPlaySettings, TROT_TRAP_PLAY_PARAMETERS)
  learning::TileCoding coding() const;  // the paper's coding with these tilings, memory and widths
};

class TrapPlay {
 public:
  explicit TrapPlay(const TrapPlaySettings& settings);
  // Loads the weights file (at start-up, not in the cognition cycle). On a refused file the
  // learner keeps no weights, error() holds the loader's file:line message and timing() is "hand".
  void load();

  bool learned() const { return learned_; }
  const char* timing() const { return learned_ && settings_.timing == "learned" ? "learned" : "hand"; }
  // The greedy action for (x mm, dx mm per 40 ms); only when learned().
  learning::TrapAction decide(double xMm, double dxMm) const;
  const TrapPlaySettings& settings() const { return settings_; }
  const std::string& error() const { return error_; }

 private:
  TrapPlaySettings settings_;
  std::unique_ptr<learning::TrapLearner> learner_;
  bool learned_ = false;
  std::string error_;
};

}  // namespace trot::behaviors
