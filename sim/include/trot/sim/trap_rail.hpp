#pragma once
// The training equipment of the Jolly Pochie paper, ch. 4.2-4.3, in the simulator's world: rails
// that keep ball and robot on one line, and either a slope at the rail's end that sends the kicked
// ball back (one robot) or a second robot in its place (two robots). The ball rolls in sim::World
// (Box2D, rolling friction, rebound off the robots), the robots play the real `trap` and
// `prejudge` motions through the motion library's MotionEngine, and the world's hold decides
// whether the trap takes the ball: only within the trap's contact phase, within its reach, and
// below WorldOptions::holdMaxSpeedMmS relative to the robot (a faster ball bounces off). The
// judgment is the paper's: after the 60-step trap and the 10-step pre-judgment motion the chest
// PSD must see the ball right in front of it, and still there judgeWaitS later.
//
//   TrapRail rail(TrapRailOptions{}, seed);
//   rail.kick(0);                                      // robot 0 kicks towards the slope
//   for (;;) { TrapView v = rail.view(0); ... rail.ready(0) or rail.trap(0) ... }
//   rail.fetch(0);                                     // after a failure
//
// What is not simulated: the robot's walk to fetch the ball and its kick. fetch() puts robot and
// ball in place and adds the walk's time (distance / walkMmS + fetchOverheadS) to the robot time;
// kick() sets the ball rolling from in front of the kicker. Vision is the true distance with noise
// (and, while the partner holds the ball, the too-far estimates of the paper's Fig. 4.7), not the
// renderer and the ball detector.
#include <cstdint>
#include <memory>
#include <vector>

#include "trot/motion/motion_engine.hpp"
#include "trot/sim/world.hpp"
#include "trot/util/rng.hpp"

namespace trot::sim {

struct TrapRailOptions {
  int robots = 1;          // 1: the slope at the rail's end; 2: the partner robot in its place
  bool rails = true;       // false: no rails, the ball may arrive off the line (ch. 4.7's 2-D case)
  double slopeX = 1200.0;  // mm: the foot of the slope, or the partner's chest
  double slopeAngleDeg = 15.0;
  double slopeDampingPerS = 0.3;         // extra rolling loss on the slope (the paper's slower ball)
  double nearMm = 300.0, farMm = 800.0;  // the learner's random distance from slope or partner
  double kickMinMmS = 1000.0, kickMaxMmS = 2200.0;
  double kickDirectionSigmaDeg = 3.0;  // without rails only
  double visionSigmaMm = 5.0;          // distance estimate: this plus a relative part
  double visionRelativeSigma = 0.02;
  double hiddenFactorMin = 1.3, hiddenFactorMax = 2.0;  // a ball the partner holds looks further
  double hiddenWithinMm = 300.0;                        // ... while it is this near the partner's centre
  double holdBeforeKickS = 1.0;                         // the partner holds the ball this long before its kick
  double holdMaxSpeedMmS = 1300.0;                      // the trap cannot hold a faster ball (WorldOptions)
  double walkMmS = 200.0;                               // fetching: walking speed
  double fetchOverheadS = 3.0;                          // fetching: find, grab, turn, aim and kick
  double restTimeoutS = 8.0;                            // a ball at rest this long ends the episode (it stopped short)
  double heldPsdMm = 60.0;                              // the judgment: chest PSD at most this (its floor is 50)
  double judgeWaitS = 0.5;
  WorldOptions world;
};

// What the receiver's vision reports every 40 ms (ch. 4.4): x is the ball's distance from the
// chest (mm, 0-2000), dx its change since the last view, y its lateral offset (mm, left positive).
struct TrapView {
  double x = 0.0, dx = 0.0, y = 0.0;
  double trueX = 0.0, trueSpeed = 0.0;  // for the figures: the real distance and speed towards it
};

enum class TrapOutcome : std::uint8_t { None, Held, Failed, Collision, Stopped };
const char* trapOutcomeName(TrapOutcome o);

class TrapRail {
 public:
  TrapRail(const TrapRailOptions& options, std::uint64_t seed);
  ~TrapRail();
  TrapRail(const TrapRail&) = delete;
  TrapRail& operator=(const TrapRail&) = delete;

  int robots() const { return options_.robots; }
  int partner(int robot) const { return options_.robots == 1 ? robot : 1 - robot; }
  // `kicker` kicks the ball (lying in front of it) towards the slope or its partner at a random
  // speed in [kickMinMmS, kickMaxMmS]. The partner first holds it for holdBeforeKickS, which the
  // receiver watches (ready) with the ball half hidden (Fig. 4.7); its first view comes 40 ms on.
  void kick(int kicker);
  // Puts the ball in front of `robot` at rest (the start, or the end of a fetch).
  void giveBall(int robot);
  // 40 ms with `receiver` ready (standing, watching): Collision when the ball hit it, Stopped when
  // the ball has lain still for restTimeoutS or passed it, else None.
  TrapOutcome ready(int receiver);
  // The trap and pre-judgment motions, then the PSD judgment: Held or Failed.
  TrapOutcome trap(int receiver);
  TrapView view(int receiver);
  // The robot goes to the ball, takes it to a random place on the rail and has it at its feet.
  void fetch(int robot);
  // Robot time: the world's seconds plus the fetches' walking.
  double robotTimeS() const { return world_->time() + fetchS_; }
  World& world() { return *world_; }

 private:
  void placeRobots(double learnerX);
  void physicsStep(int active, bool trapping);
  void launch();
  void standAll(int steps);
  double distance(int robot) const;  // ball centre from the robot's chest along its heading
  double lateral(int robot) const;
  bool touching(int robot) const;
  double psdReading(int robot);

  TrapRailOptions options_;
  Rng rng_;
  std::unique_ptr<World> world_;
  std::vector<std::unique_ptr<motion::MotionEngine>> engines_;
  std::vector<double> lastX_;
  double fetchS_ = 0.0;
  double restS_ = 0.0;
  int kicker_ = 0;
  double kickAtS_ = -1.0;  // world time of a pending kick (the partner holds the ball until then)
  MotionRequest pending_{};
  motion::MotionOutput lastOut_{};
};

}  // namespace trot::sim
