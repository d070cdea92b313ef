#pragma once
// The trap-learning experiments of the Jolly Pochie paper, ch. 4.5 (the loop of Fig. 4.4 around
// the simulator's training equipment, sim::TrapRail): one robot with the slope, two robots (the
// active learner AL kicks and fetches, the passive learner PL only traps and kicks back) without
// and with shared experience, after optional pre-learning alone or in pairs, and groups of such
// set-ups whose robots all share their episodes. One call is one seed.
#include <cstdint>
#include <string>
#include <vector>

#include "trot/behaviors/trap_learner.hpp"
#include "trot/sim/trap_rail.hpp"

namespace trot::tools::trap {

enum class Prelearn { None, Solo, Pair };

struct TrainingOptions {
  int robots = 1;        // per set-up: 1 (slope) or 2 (AL and PL)
  int group = 1;         // set-ups trained side by side; with share, every robot hears every other
  bool share = false;    // experience sharing (ch. 4.5.3)
  int episodes = 0;      // stop after this many episodes of robot 0 (0: no limit)
  double minutes = 0.0;  // stop after this much robot time per set-up (0: no limit)
  Prelearn prelearn = Prelearn::None;
  double prelearnMinutes = 60.0;
  bool lateral = false;  // the ball's lateral offset in the state (3-D tile coding)
  sim::TrapRailOptions rail;
  learning::SarsaParameters sarsa;
  learning::TileCoding coding;
  std::string weightsDir;   // where the pre-learnt and final weights files go ("" : nowhere)
  std::string loadWeights;  // start every learner from this file ("" : zero weights)
};

struct EpisodeRecord {
  int phase = 1;                          // 0: pre-learning, 1: the experiment
  int setup = 0, robot = 0, episode = 0;  // episode: 1-based, per robot and phase
  sim::TrapOutcome outcome = sim::TrapOutcome::None;
  double x = 0.0, dx = 0.0, y = 0.0;  // the state of the last decision (the trap's, or the last ready)
  double trueX = 0.0, trueSpeed = 0.0;
  int decisions = 0;
  double robotTimeS = 0.0;  // of its set-up, since the phase began
};

struct TrainingResult {
  std::uint64_t seed = 0;
  std::vector<EpisodeRecord> episodes;
  double robotTimeS = 0.0;  // the experiment phase, per set-up (the longest)
  double prelearnRobotTimeS = 0.0;
  double wallS = 0.0;
};

// Throws std::invalid_argument for options out of range (naming the option).
void checkOptions(const TrainingOptions& o);
TrainingResult train(const TrainingOptions& o, std::uint64_t seed);

// The first episode count E (of `robot` in the experiment phase, set-up 0) whose last `window`
// episodes succeeded at least `rate` of the time; -1 if never.
int episodesToRate(const std::vector<EpisodeRecord>& episodes, int robot, double rate, int window);
// Successes per block of `block` episodes of `robot` (phase 1, all set-ups averaged), as rates.
std::vector<double> blockRates(const std::vector<EpisodeRecord>& episodes, int robot, int block);

}  // namespace trot::tools::trap
