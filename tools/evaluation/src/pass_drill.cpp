#include "trot/evaluation/pass_drill.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace trot::evaluation {
namespace {

static_assert(static_cast<int>(PassResult::NoTrap) == static_cast<int>(TrapCause::NoTrap) &&
                  kPassResultCount == kTrapCauseCount + 1,
              "a pass's result is its attempt's cause, or not handed over");

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("pass drill: " + what);
}

}  // namespace

void checkPassDrillOptions(const PassDrillOptions& o) {
  require(o.passes >= 1, "passes must be at least 1, not " + std::to_string(o.passes));
  require(o.nearMm >= 300.0 && o.farMm >= o.nearMm && o.farMm <= 4000.0,
          "near/far must satisfy 300 <= near <= far <= 4000 mm");
  require(o.speedMinMmS >= 100.0 && o.speedMaxMmS >= o.speedMinMmS && o.speedMaxMmS <= 5000.0,
          "speed min/max must satisfy 100 <= min <= max <= 5000 mm/s");
  require(o.aimSigmaMm >= 0.0 && o.aimSigmaMm <= 500.0, "aim sigma must be 0-500 mm");
  require(o.settleS >= 0.0 && o.settleS <= 10.0, "settle must be 0-10 s");
  require(o.timeoutS >= 1.0 && o.timeoutS <= 60.0, "timeout must be 1-60 s");
}

const char* passResultName(PassResult r) {
  if (r == PassResult::NotHandedOver) return "not_handed_over";
  return trapCauseName(static_cast<TrapCause>(static_cast<int>(r)));
}

PassDrill::PassDrill(const PassDrillOptions& o, std::uint64_t seed, int receiver)
    : o_(o), rng_(Rng::stream(seed, 0x7A55)), receiver_(receiver) {
  checkPassDrillOptions(o);
  passes_.reserve(static_cast<std::size_t>(o.passes));
}

// A receiver pose and a passer's spot in front of it, both inside the margin.
void PassDrill::place(sim::World& world, const TrapAttemptLog& log, double timeS) {
  const double hx = world.field().halfLength() - o_.marginMm, hy = world.field().halfWidth() - o_.marginMm;
  for (;;) {
    const double x = rng_.uniform(-hx, hx), y = rng_.uniform(-hy, hy);
    const double theta = rng_.uniform(-std::numbers::pi, std::numbers::pi);
    const double d = rng_.uniform(o_.nearMm, o_.farMm);
    const double bearing = rng_.uniform(-0.3, 0.3);  // the passer is roughly where the receiver looks
    const double bx = x + d * std::cos(theta + bearing), by = y + d * std::sin(theta + bearing);
    if (std::abs(bx) > hx || std::abs(by) > hy) continue;
    world.placeRobot(receiver_, x, y, theta);
    world.placeBall(bx, by);
    world.setBallVelocity(0.0, 0.0);
    ballX_ = bx;
    ballY_ = by;
    current_ = PassRecord{};
    current_.pass = static_cast<int>(passes_.size()) + 1;
    current_.distanceMm = d;
    break;
  }
  firstAttempt_ = log.attempts().size();
  phase_ = Phase::Settle;
  phaseS_ = timeS;
}

// The ball rolls at a point aimMm beside the receiver's chest.
void PassDrill::launch(sim::World& world, double timeS) {
  const sim::SimRobot& r = world.robot(receiver_);
  const double aim = o_.aimSigmaMm * rng_.normal();
  const double speed = rng_.uniform(o_.speedMinMmS, o_.speedMaxMmS);
  const double c = std::cos(r.theta), s = std::sin(r.theta);
  const double tx = r.x + c * TrapAttemptLog::kChestMm - s * aim, ty = r.y + s * TrapAttemptLog::kChestMm + c * aim;
  const double dx = tx - world.ballX(), dy = ty - world.ballY(), n = std::max(1.0, std::hypot(dx, dy));
  world.setBallVelocity(speed * dx / n, speed * dy / n);
  current_.launchS = timeS;
  current_.speedMmS = speed;
  current_.aimMm = aim;
  phase_ = Phase::Rolling;
  phaseS_ = timeS;
}

// The pass is over when its attempt has ended, or with none running when the ball stopped, went
// past the receiver or the time is up.
bool PassDrill::over(const sim::World& world, const TrapAttemptLog& log, double timeS) {
  const auto& attempts = log.attempts();
  bool running = false;
  for (std::size_t i = firstAttempt_; i < attempts.size(); ++i) {
    if (attempts[i].robot != receiver_) continue;
    if (!attempts[i].closed) {
      running = true;
    } else if (attempts[i].endS >= current_.launchS) {
      current_.attempt = static_cast<int>(i);
      current_.result = static_cast<PassResult>(static_cast<int>(attempts[i].cause));
    }
  }
  const double age = timeS - phaseS_;
  if (running) return age > 2.0 * o_.timeoutS;
  if (current_.attempt >= 0) return true;
  const sim::SimRobot& r = world.robot(receiver_);
  const double ahead = std::cos(r.theta) * (world.ballX() - r.x) + std::sin(r.theta) * (world.ballY() - r.y);
  const bool stopped = age > 0.5 && world.ballSpeed() < 30.0;
  return stopped || ahead < -300.0 || age > o_.timeoutS;
}

void PassDrill::step(sim::World& world, const TrapAttemptLog& log, double timeS) {
  if (done()) return;
  switch (phase_) {
    case Phase::Place:
      place(world, log, timeS);
      return;
    case Phase::Settle:
      if (timeS - phaseS_ < o_.settleS) {
        world.placeBall(ballX_, ballY_);  // lies still even if the receiver walks into it
        world.setBallVelocity(0.0, 0.0);
        return;
      }
      launch(world, timeS);
      return;
    case Phase::Rolling:
      if (!over(world, log, timeS)) return;
      current_.endS = timeS;
      passes_.push_back(current_);
      phase_ = Phase::Place;
      return;
  }
}

nlohmann::json PassDrill::summary() const {
  nlohmann::json results;
  for (int k = 0; k < kPassResultCount; ++k) results[passResultName(static_cast<PassResult>(k))] = 0;
  int caught = 0;
  for (const PassRecord& p : passes_) {
    results[passResultName(p.result)] = results[passResultName(p.result)].get<int>() + 1;
    caught += p.result == PassResult::Caught ? 1 : 0;
  }
  const double n = static_cast<double>(passes_.size());
  return {{"passes", passes_.size()},
          {"results", results},
          {"caught", caught},
          {"caught_per_100", n > 0.0 ? std::round(1000.0 * caught / n) / 10.0 : 0.0}};
}

}  // namespace trot::evaluation
