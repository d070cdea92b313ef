#include "trot/evaluation/receptions.hpp"

#include <cmath>
#include <cstring>
#include <string_view>

namespace trot::evaluation {
namespace {

std::string_view motionOf(const sim::SimRobot& r) {
  return {r.targets.motion.data(), strnlen(r.targets.motion.data(), r.targets.motion.size())};
}

}  // namespace

ReceptionTally::ReceptionTally(int robots) : robots_(static_cast<std::size_t>(robots)) {}

bool ReceptionTally::arriving(const sim::World& w, int i) const {
  const sim::SimRobot& r = w.robot(i);
  if (r.removed || r.fallen || w.lastTouch() < 0 || w.lastTouch() == i || w.ballSpeed() < kArrivalSpeedMmS)
    return false;
  const double c = std::cos(r.theta), s = std::sin(r.theta);
  const double dx = w.ballX() - r.x, dy = w.ballY() - r.y;
  const double ahead = c * dx + s * dy, side = -s * dx + c * dy;
  const double towards = c * w.ballVx() + s * w.ballVy();  // along the robot's heading
  return ahead > sim::World::kBallLevelFrontMm && ahead < sim::World::kBallLevelFrontMm + kReachAheadMm &&
         std::abs(side) < kReachSideMm && towards < -kArrivalSpeedMmS * 0.5;
}

void ReceptionTally::judge(const sim::World& w, int i, bool inPlay, double timeS) {
  Robot& t = robots_[static_cast<std::size_t>(i)];
  const sim::SimRobot& r = w.robot(i);
  const std::string_view name = motionOf(r);
  const bool restarted = r.targets.motionStep < t.prevStep;
  const bool trapping = name == "trap";
  const bool judging = name == "prejudge";
  if (inPlay && trapping && (!t.trapping || restarted)) ++t.traps;
  if (inPlay && t.judging && (!judging || restarted)) {
    if (w.chestRangeMm(i) <= kHeldMm) {
      ++t.held;
      if (timeS - t.arrivalAt <= kCatchWindowS) ++t.caught;
    }
  }
  t.trapping = trapping;
  t.judging = judging;
  t.prevStep = r.targets.motionStep;
}

void ReceptionTally::add(const sim::World& w, bool inPlay, double timeS) {
  int touches = 0;
  for (int i = 0; i < w.robotCount(); ++i) touches += w.robot(i).touches + w.robot(i).kicks;
  if (touches != touchSum_ || w.lastTouch() != lastTouch_) ++touchSerial_;
  touchSum_ = touches;
  lastTouch_ = w.lastTouch();
  for (int i = 0; i < w.robotCount(); ++i) {
    judge(w, i, inPlay, timeS);
    Robot& t = robots_[static_cast<std::size_t>(i)];
    if (inPlay && t.arrivalTouch != touchSerial_ && arriving(w, i)) {
      ++t.arrivals;
      t.arrivalTouch = touchSerial_;
      t.arrivalAt = timeS;
    }
  }
}

nlohmann::json ReceptionTally::robotJson(int robot) const {
  const Robot& t = robots_[static_cast<std::size_t>(robot)];
  return {{"arrivals", t.arrivals}, {"traps", t.traps}, {"held", t.held}, {"caught", t.caught}};
}

nlohmann::json ReceptionTally::teamJson(const sim::World& w, sim::Uniform team) const {
  int arrivals = 0, traps = 0, held = 0, caught = 0;
  for (int i = 0; i < w.robotCount(); ++i) {
    if (w.robot(i).team != team) continue;
    const Robot& t = robots_[static_cast<std::size_t>(i)];
    arrivals += t.arrivals, traps += t.traps, held += t.held, caught += t.caught;
  }
  return {{"arrivals", arrivals}, {"traps", traps}, {"held", held}, {"caught", caught}};
}

}  // namespace trot::evaluation
