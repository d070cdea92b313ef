#pragma once
// Kicks: shots at goal (NUbots Table 3, CMDragons' attack ratio) and the NUbots pass counts.
//
// A kick's path is the straight line the ball starts on, from where it lay before the kick, in
// the direction it moved over the first kDirectionS (or until someone else touched it or play
// stopped), as far as it would roll on the carpet (its speed over the ball's damping).
//  - shot: a kick whose path crosses the opponent's goal line between the posts (on target) or
//    within nearPostMm of a post (off target).
//  - pass (catch): the next robot to touch the ball after the kick is a team-mate of the kicker,
//    within passWindowS.
//  - pass (near): not a catch, but the kick went towards a team-mate (within passConeRad of the
//    line to it, no farther than the ball would roll) and that team-mate came within nearMm of
//    the ball before an opponent touched it, it left play or the window closed.
#include <array>
#include <vector>

#include "trot/evaluation/frame.hpp"

namespace trot::evaluation {

struct KickOptions {
  double ballDampingPerS = 0.5;  // the World's linear damping of the ball
  double nearPostMm = 300.0;
  double directionS = 0.1;
  double passWindowS = 4.0;
  double passConeRad = 0.52;  // 30 degrees
  double nearMm = 350.0;
};

struct Shot {
  double matchTime = 0.0;
  int team = 0;
  int player = 0;
  double x = 0.0, y = 0.0;  // where the ball lay, field frame
  double crossY = 0.0;      // where the path crosses the goal line, the team's frame
  bool onTarget = false;
};

struct KickCounts {
  int kicks = 0;
  int shotsOnTarget = 0;
  int shotsOffTarget = 0;
  int passCatch = 0;
  int passNear = 0;
  int shots() const { return shotsOnTarget + shotsOffTarget; }
};

class KickTracker {
 public:
  KickTracker(Geometry geometry, KickOptions options);
  void add(const Frame& frame);
  // Ends the kick still in flight (as play stopping would).
  void finish();
  const KickCounts& counts(int team) const { return counts_[static_cast<std::size_t>(team)]; }
  const std::vector<Shot>& shots() const { return shots_; }

 private:
  struct Pending {
    bool active = false;
    bool resolved = false;  // its direction is known
    int robot = -1;
    int team = 0;
    int player = 0;
    double startT = 0.0;  // time of the step before the kick: the ball lay at (x0, y0)
    double matchTime = 0.0;
    double x0 = 0.0, y0 = 0.0;
    double ux = 0.0, uy = 0.0;  // unit direction, field frame
    double reachMm = 0.0;
    std::uint32_t aimedAt = 0;   // team-mates the kick went towards
    std::uint32_t cameNear = 0;  // of those, who came within nearMm of the ball
  };
  void resolve(const Frame& frame, double ballX, double ballY, double t);
  void classifyShot(const Frame& frame);
  void aim(const Frame& frame);
  void end(bool caught);
  void start(const Frame& frame, int robot);

  Geometry geometry_;
  KickOptions options_;
  Pending pending_;
  std::array<KickCounts, kTeams> counts_{};
  std::vector<Shot> shots_;
  bool havePrevious_ = false;
  double prevBallX_ = 0.0, prevBallY_ = 0.0, prevT_ = 0.0;
  int prevLastTouch_ = -1;
};

}  // namespace trot::evaluation
