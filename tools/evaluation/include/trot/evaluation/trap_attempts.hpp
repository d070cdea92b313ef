#pragma once
// The receive skill's attempts in a `trot match`, robot by robot, to measure why a trap fails:
// each cognition frame of an attempt the state the learner saw (x ahead of the chest and dx per
// 40 ms, from the robot's ball model) beside the same from the simulator's truth; the trap's
// start against the moment the ball entered the trap's reach; and the outcome:
//  - caught: the pre-judgment ended with the chest range at most ReceptionTally::kHeldMm;
//  - psd_missed: the trap held the ball (the world's hold) but the chest range did not say so;
//  - too_late: the ball touched the robot before the trap's contact phase (or with no trap);
//  - too_early: the contact phase ended before the ball came into reach;
//  - off_axis: the ball never came within the trap's reach (it passed beside or stopped);
//  - no_trap: the attempt ended (ball lost, stopped, the skill gave up) with neither trap nor touch.
// Arrivals (ReceptionTally's) at a robot that was not receiving and did not start within
// kHandOverS are counted as not_handed_over. Fed only when the skill is in play.
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "trot/sim/world.hpp"

namespace trot::evaluation {

enum class ReceiveState { Off, Face, Trap, Judge, Finish };

// What one robot's behaviour was doing in a cognition frame, from its blackboard.
struct TrapBelief {
  ReceiveState state = ReceiveState::Off;
  bool seen = false;
  double xMm = 0.0, dxMm = 0.0;  // the learner's state (receive.lua K.state), unclamped
};

enum class TrapCause { Caught, PsdMissed, TooLate, TooEarly, OffAxis, NoTrap };
inline constexpr int kTrapCauseCount = 6;
const char* trapCauseName(TrapCause c);

struct TrapDecision {
  int attempt = 0;
  double timeS = 0.0;
  double xMm = 0.0, dxMm = 0.0;          // as the learner saw them
  double trueXMm = 0.0, trueDxMm = 0.0;  // the ball's centre ahead of the chest, and its change per frame
  bool seen = false;
  bool trap = false;  // the skill started the trap after this decision
};

struct TrapAttempt {
  int robot = 0;
  double startS = 0.0, endS = -1.0;
  double trapS = -1.0;     // the trap motion's first step (-1: none)
  double reachS = -1.0;    // the ball first within the trap's reach (-1: never)
  double touchS = -1.0;    // the ball touched the robot before the trap's contact phase (-1: not)
  double closestMm = 1e9;  // the ball's closest approach to the trap's point
  double sideAtClosestMm = 0.0;
  bool heldByWorld = false;  // the world's hold had the ball at the trap's last step
  bool judged = false;       // the pre-judgment ended
  double chestMm = 0.0;      // the chest range then (negative: the ball pressed into the chest)
  TrapCause cause = TrapCause::NoTrap;
  bool closed = false;  // over, and its cause set
};

class TrapAttemptLog {
 public:
  static constexpr double kChestMm = 150.0;       // the learner's x counts from the chest (receive.lua)
  static constexpr double kReachPointMm = 140.0;  // trap.motion: effect point 140 0, reach 90
  static constexpr double kReachMm = 90.0;
  static constexpr double kContactStartS = 0.12;  // trap.motion: contact steps 24-59 of 5 ms
  static constexpr double kContactEndS = 0.30;
  static constexpr double kHandOverS = 1.0;
  static constexpr double kFrameS = 0.04;  // the cognition frame: one decision each

  explicit TrapAttemptLog(int robots);
  // Every cognition frame (before the world step that follows it), per robot.
  void decide(const sim::World& world, int robot, const TrapBelief& belief, double timeS);
  // After every world step; `arrived`: ReceptionTally counted an arrival at this robot this step.
  void step(const sim::World& world, int robot, bool arrived, double timeS);
  // At the end of the match: closes the attempts still running.
  void close(double timeS);

  const std::vector<TrapAttempt>& attempts() const { return attempts_; }
  const std::vector<TrapDecision>& decisions() const { return decisions_; }
  // Per team: attempts by cause, arrivals, not handed over, and the trap's start against the
  // ball's entry into reach (median and quartiles, ms; positive: the trap started first).
  nlohmann::json teamJson(const sim::World& world, sim::Uniform team) const;
  void writeCsv(const std::string& attemptsPath, const std::string& decisionsPath) const;

 private:
  struct Robot {
    int attempt = -1;  // index into attempts_ of the running one
    ReceiveState state = ReceiveState::Off;
    int touches = 0;
    std::string_view lastMotion;
    bool trapping = false, judging = false;
    double pendingArrivalS = -1.0;
    int arrivals = 0, notHandedOver = 0;
    double lastEndS = -1e9;
  };
  void begin(const sim::World& world, int robot, double timeS);
  void end(int robot, double timeS);
  void track(const sim::World& world, int robot, TrapAttempt& a, double timeS);
  static TrapCause classify(const TrapAttempt& a);
  std::vector<Robot> robots_;
  std::vector<TrapAttempt> attempts_;
  std::vector<TrapDecision> decisions_;
};

}  // namespace trot::evaluation
