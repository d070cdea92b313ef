#pragma once
// A passing drill in the match simulator: one receiver runs the whole firmware (renderer, vision,
// ball model, behaviour with the receive skill, motions, physics) and gets pass after pass. Each
// pass: the receiver stands at a random spot of the field, the ball lies still where the passer
// stands (nearMm-farMm in front of it) for settleS, then rolls at the receiver at a random speed,
// aimed aimSigmaMm (one sigma) beside its chest, as a partner's kick would send it. The pass ends
// when the receive skill's attempt for it has ended (its cause is the pass's result, from
// TrapAttemptLog), or, with no attempt, when the ball stopped, passed the robot or timeoutS went
// by (not handed over). Seeded; the same seed gives the same passes.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "trot/evaluation/trap_attempts.hpp"
#include "trot/sim/world.hpp"
#include "trot/util/rng.hpp"

namespace trot::evaluation {

struct PassDrillOptions {
  int passes = 100;
  double nearMm = 1000.0, farMm = 2500.0;  // the passer's distance from the receiver
  double speedMinMmS = 800.0, speedMaxMmS = 1800.0;
  double aimSigmaMm = 50.0;
  double settleS = 0.8;
  double timeoutS = 6.0;
  double marginMm = 400.0;  // the receiver and the ball stay this far inside the field lines
};

// Throws std::invalid_argument naming the option that is out of range.
void checkPassDrillOptions(const PassDrillOptions& o);

enum class PassResult { Caught, PsdMissed, TooLate, TooEarly, OffAxis, NoTrap, NotHandedOver };
inline constexpr int kPassResultCount = 7;
const char* passResultName(PassResult r);

struct PassRecord {
  int pass = 0;
  double launchS = 0.0, endS = 0.0;
  double distanceMm = 0.0, speedMmS = 0.0, aimMm = 0.0;
  int attempt = -1;  // the TrapAttemptLog attempt that received it (-1: none)
  PassResult result = PassResult::NotHandedOver;
};

class PassDrill {
 public:
  PassDrill(const PassDrillOptions& o, std::uint64_t seed, int receiver);
  // Before every world step while the ball is in play.
  void step(sim::World& world, const TrapAttemptLog& log, double timeS);
  bool done() const { return static_cast<int>(passes_.size()) >= o_.passes; }
  const std::vector<PassRecord>& passes() const { return passes_; }
  // The passes by result and the catches per 100 passes.
  nlohmann::json summary() const;

 private:
  enum class Phase { Place, Settle, Rolling };
  void place(sim::World& world, const TrapAttemptLog& log, double timeS);
  void launch(sim::World& world, double timeS);
  bool over(const sim::World& world, const TrapAttemptLog& log, double timeS);
  PassDrillOptions o_;
  Rng rng_;
  int receiver_;
  Phase phase_ = Phase::Place;
  double phaseS_ = 0.0;
  std::size_t firstAttempt_ = 0;  // attempts before this pass's placement
  double ballX_ = 0.0, ballY_ = 0.0;
  PassRecord current_;
  std::vector<PassRecord> passes_;
};

}  // namespace trot::evaluation
