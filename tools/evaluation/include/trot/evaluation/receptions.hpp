#pragma once
// Balls received by the trap in a `trot match`, per robot, seen from the world's truth:
//  - arrival: a ball last touched by another robot (team-mate or opponent) rolls into the robot's
//    reach (in front of its chest, kReachAheadMm ahead and kReachSideMm to each side) faster than
//    kArrivalSpeedMmS towards it; counted once per kick or touch of that ball;
//  - trap: the robot starts the `trap` motion;
//  - held: the `prejudge` motion that follows ends with the chest PSD (its range before noise) at
//    most kHeldMm, the receive skill's judgment (behavior.trap.held_mm);
//  - caught: a held ball within kCatchWindowS of an arrival at that robot.
// Only steps in play count.
#include <nlohmann/json.hpp>
#include <vector>

#include "trot/sim/world.hpp"

namespace trot::evaluation {

class ReceptionTally {
 public:
  static constexpr double kArrivalSpeedMmS = 300.0;
  static constexpr double kReachAheadMm = 300.0;
  static constexpr double kReachSideMm = 120.0;
  static constexpr double kHeldMm = 60.0;
  static constexpr double kCatchWindowS = 3.0;

  explicit ReceptionTally(int robots);
  // After every world step.
  void add(const sim::World& world, bool inPlay, double timeS);
  // {arrivals, traps, held, caught} of one robot, or summed over a team's robots.
  nlohmann::json robotJson(int robot) const;
  nlohmann::json teamJson(const sim::World& world, sim::Uniform team) const;
  int arrivals(int robot) const { return robots_[static_cast<std::size_t>(robot)].arrivals; }

 private:
  struct Robot {
    int arrivals = 0, traps = 0, held = 0, caught = 0;
    long long arrivalTouch = -1;  // the touch serial of its last arrival
    double arrivalAt = -1e9;
    bool trapping = false;  // playing trap, last step
    bool judging = false;   // playing prejudge, last step
    unsigned prevStep = 0;
  };
  bool arriving(const sim::World& world, int i) const;
  void judge(const sim::World& world, int i, bool inPlay, double timeS);
  std::vector<Robot> robots_;
  long long touchSerial_ = 0;  // counts touches and kicks of the ball
  int lastTouch_ = -1;
  int touchSum_ = 0;
};

}  // namespace trot::evaluation
