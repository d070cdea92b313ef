#include "trot/evaluation/trap_attempts.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "trot/evaluation/receptions.hpp"

namespace trot::evaluation {
namespace {

std::string_view motionOf(const sim::SimRobot& r) {
  return {r.targets.motion.data(), strnlen(r.targets.motion.data(), r.targets.motion.size())};
}

struct Relative {
  double ahead = 0.0, side = 0.0;  // the ball's centre in the robot's frame
};

Relative ballOf(const sim::World& w, int i) {
  const sim::SimRobot& r = w.robot(i);
  const double c = std::cos(r.theta), s = std::sin(r.theta);
  const double dx = w.ballX() - r.x, dy = w.ballY() - r.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

// The value at fraction q of the sorted values (0 when there are none).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)))];
}

bool active(ReceiveState s) { return s != ReceiveState::Off && s != ReceiveState::Finish; }

}  // namespace

const char* trapCauseName(TrapCause c) {
  switch (c) {
    case TrapCause::Caught:
      return "caught";
    case TrapCause::PsdMissed:
      return "psd_missed";
    case TrapCause::TooLate:
      return "too_late";
    case TrapCause::TooEarly:
      return "too_early";
    case TrapCause::OffAxis:
      return "off_axis";
    case TrapCause::NoTrap:
      return "no_trap";
  }
  return "?";
}

TrapAttemptLog::TrapAttemptLog(int robots) : robots_(static_cast<std::size_t>(robots)) {
  attempts_.reserve(256);
  decisions_.reserve(8192);
}

void TrapAttemptLog::begin(const sim::World& world, int robot, double timeS) {
  Robot& r = robots_[static_cast<std::size_t>(robot)];
  if (r.attempt >= 0) end(robot, timeS);
  r.attempt = static_cast<int>(attempts_.size());
  r.touches = world.robot(robot).touches;
  r.pendingArrivalS = -1.0;
  TrapAttempt a;
  a.robot = robot;
  a.startS = timeS;
  attempts_.push_back(a);
}

void TrapAttemptLog::end(int robot, double timeS) {
  Robot& r = robots_[static_cast<std::size_t>(robot)];
  TrapAttempt& a = attempts_[static_cast<std::size_t>(r.attempt)];
  if (a.endS < 0.0) a.endS = timeS;
  a.cause = classify(a);
  a.closed = true;
  r.attempt = -1;
  r.lastEndS = timeS;
}

void TrapAttemptLog::decide(const sim::World& world, int robot, const TrapBelief& b, double timeS) {
  Robot& r = robots_[static_cast<std::size_t>(robot)];
  const ReceiveState before = r.state;
  r.state = b.state;
  if (b.state == ReceiveState::Face && (before == ReceiveState::Off || before == ReceiveState::Finish))
    begin(world, robot, timeS);
  if (r.attempt < 0) return;
  TrapAttempt& a = attempts_[static_cast<std::size_t>(r.attempt)];
  if (!active(b.state) && a.endS < 0.0) a.endS = timeS;  // closed once the motions are over (step)
  const bool trapNow = before == ReceiveState::Face && b.state == ReceiveState::Trap;
  if (trapNow && !decisions_.empty() && decisions_.back().attempt == r.attempt) decisions_.back().trap = true;
  if (b.state != ReceiveState::Face) return;
  const Relative ball = ballOf(world, robot);
  const double trueX = ball.ahead - kChestMm;
  const bool first = decisions_.empty() || decisions_.back().attempt != r.attempt;
  // The first decision of an attempt has no previous one: its true dx is the ball's velocity
  // towards the robot over one frame (the robot's own motion left out).
  const sim::SimRobot& body = world.robot(robot);
  const double towards = std::cos(body.theta) * world.ballVx() + std::sin(body.theta) * world.ballVy();
  const double trueDx = first ? towards * kFrameS : trueX - decisions_.back().trueXMm;
  TrapDecision d{r.attempt, timeS, b.xMm, b.dxMm, trueX, trueDx, b.seen, false};
  decisions_.push_back(d);
}

void TrapAttemptLog::track(const sim::World& world, int robot, TrapAttempt& a, double timeS) {
  Robot& r = robots_[static_cast<std::size_t>(robot)];
  const sim::SimRobot& body = world.robot(robot);
  const Relative ball = ballOf(world, robot);
  const double toPoint = std::hypot(ball.ahead - kReachPointMm, ball.side);
  if (toPoint < a.closestMm) {
    a.closestMm = toPoint;
    a.sideAtClosestMm = ball.side;
  }
  if (a.reachS < 0.0 && toPoint <= kReachMm) a.reachS = timeS;
  if (body.touches != r.touches && a.touchS < 0.0 && (a.trapS < 0.0 || timeS < a.trapS + kContactStartS))
    a.touchS = timeS;
  r.touches = body.touches;
}

void TrapAttemptLog::step(const sim::World& world, int robot, bool arrived, double timeS) {
  Robot& r = robots_[static_cast<std::size_t>(robot)];
  const sim::SimRobot& body = world.robot(robot);
  const std::string_view name = motionOf(body);
  const bool trapping = name == "trap", judging = name == "prejudge";
  if (r.attempt >= 0) {
    TrapAttempt& a = attempts_[static_cast<std::size_t>(r.attempt)];
    if (trapping && !r.trapping && a.trapS < 0.0) a.trapS = timeS;
    if (trapping) a.heldByWorld = body.holding;
    if (r.judging && !judging) {
      a.judged = true;
      a.chestMm = world.chestRangeMm(robot);
    }
    track(world, robot, a, timeS);
    if (a.endS >= 0.0 && !trapping && !judging) end(robot, a.endS);
  }
  r.trapping = trapping;
  r.judging = judging;
  if (arrived) {
    ++r.arrivals;
    if (r.attempt < 0 && timeS - r.lastEndS > kHandOverS) r.pendingArrivalS = timeS;
  }
  if (r.attempt >= 0) r.pendingArrivalS = -1.0;
  if (r.pendingArrivalS >= 0.0 && timeS - r.pendingArrivalS > kHandOverS) {
    ++r.notHandedOver;
    r.pendingArrivalS = -1.0;
  }
}

void TrapAttemptLog::close(double timeS) {
  for (std::size_t i = 0; i < robots_.size(); ++i)
    if (robots_[i].attempt >= 0) end(static_cast<int>(i), timeS);
}

TrapCause TrapAttemptLog::classify(const TrapAttempt& a) {
  if (a.judged && a.chestMm <= ReceptionTally::kHeldMm) return TrapCause::Caught;
  if (a.heldByWorld) return TrapCause::PsdMissed;
  if (a.touchS >= 0.0) return TrapCause::TooLate;
  const bool beside = a.closestMm > kReachMm && std::abs(a.sideAtClosestMm) > kReachMm;
  if (a.trapS < 0.0) return beside ? TrapCause::OffAxis : TrapCause::NoTrap;
  if (a.reachS < 0.0) return beside ? TrapCause::OffAxis : TrapCause::TooEarly;
  if (a.reachS > a.trapS + kContactEndS) return TrapCause::TooEarly;
  return TrapCause::TooLate;  // in reach before the contact phase, and gone when it began
}

nlohmann::json TrapAttemptLog::teamJson(const sim::World& world, sim::Uniform team) const {
  std::array<int, kTrapCauseCount> causes{};
  std::vector<double> lead;  // the ball's entry into reach after the trap's start, ms
  int count = 0, traps = 0, arrivals = 0, notHandedOver = 0;
  for (const TrapAttempt& a : attempts_) {
    if (world.robot(a.robot).team != team || !a.closed) continue;
    ++count;
    ++causes[static_cast<std::size_t>(a.cause)];
    if (a.trapS >= 0.0) ++traps;
    if (a.trapS >= 0.0 && a.reachS >= 0.0) lead.push_back((a.reachS - a.trapS) * 1000.0);
  }
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (world.robot(static_cast<int>(i)).team != team) continue;
    arrivals += robots_[i].arrivals;
    notHandedOver += robots_[i].notHandedOver;
  }
  nlohmann::json c;
  for (int k = 0; k < kTrapCauseCount; ++k)
    c[trapCauseName(static_cast<TrapCause>(k))] = causes[static_cast<std::size_t>(k)];
  return {{"attempts", count},
          {"traps", traps},
          {"causes", c},
          {"arrivals", arrivals},
          {"not_handed_over", notHandedOver},
          {"reach_after_trap_ms",
           {{"n", lead.size()},
            {"q25", quantile(lead, 0.25)},
            {"median", quantile(lead, 0.5)},
            {"q75", quantile(lead, 0.75)}}}};
}

void TrapAttemptLog::writeCsv(const std::string& attemptsPath, const std::string& decisionsPath) const {
  std::ofstream a(attemptsPath), d(decisionsPath);
  if (!a || !d) throw std::runtime_error("cannot write " + attemptsPath + " or " + decisionsPath);
  a << "attempt,robot,start_s,end_s,trap_s,reach_s,touch_s,closest_mm,side_mm,held_by_world,judged,chest_mm,cause\n";
  for (std::size_t i = 0; i < attempts_.size(); ++i) {
    const TrapAttempt& t = attempts_[i];
    a << i << ',' << t.robot << ',' << t.startS << ',' << t.endS << ',' << t.trapS << ',' << t.reachS << ',' << t.touchS
      << ',' << t.closestMm << ',' << t.sideAtClosestMm << ',' << (t.heldByWorld ? 1 : 0) << ',' << (t.judged ? 1 : 0)
      << ',' << t.chestMm << ',' << trapCauseName(t.cause) << '\n';
  }
  d << "attempt,time_s,x_mm,dx_mm,true_x_mm,true_dx_mm,seen,trap\n";
  for (const TrapDecision& t : decisions_)
    d << t.attempt << ',' << t.timeS << ',' << t.xMm << ',' << t.dxMm << ',' << t.trueXMm << ',' << t.trueDxMm << ','
      << (t.seen ? 1 : 0) << ',' << (t.trap ? 1 : 0) << '\n';
}

}  // namespace trot::evaluation
