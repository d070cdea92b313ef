#include "trot/sim/trap_rail.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "trot/framework/field_model.hpp"
#include "trot/motion/motion_engine.hpp"

namespace trot::sim {
namespace {
constexpr double kStepS = motion::kMotionStepMs / 1000.0;
constexpr int kStepsPerView = 8;              // 40 ms, the camera's frame (ch. 4.4)
constexpr double kChestMm = 150.0;            // body centre to chest (the PSD's place)
constexpr double kBallAheadMm = 200.0;        // a ball at a robot's feet, before its kick
constexpr double kRollingFactor = 5.0 / 7.0;  // a rolling ball feels 5/7 of the slope's pull
constexpr double kGravityMmS2 = 9810.0;
constexpr double kSlopeTurnMmS = 12.0;
constexpr double kContactMarginMm = 13.0;

WorldOptions worldOptions(const TrapRailOptions& o) {
  WorldOptions w = o.world;
  w.holdMaxSpeedMmS = o.holdMaxSpeedMmS;
  return w;
}

MotionRequest keyframe(const char* name) {
  MotionRequest r;
  r.kind = MotionKind::Keyframe;
  std::strncpy(r.motion.data(), name, r.motion.size() - 1);
  return r;
}
}  // namespace

const char* trapOutcomeName(TrapOutcome o) {
  switch (o) {
    case TrapOutcome::Held:
      return "held";
    case TrapOutcome::Failed:
      return "failed";
    case TrapOutcome::Collision:
      return "collision";
    case TrapOutcome::Stopped:
      return "stopped";
    case TrapOutcome::None:
      break;
  }
  return "none";
}

TrapRail::TrapRail(const TrapRailOptions& options, std::uint64_t seed)
    : options_(options),
      rng_(Rng::stream(seed, 0x5241494C)),
      world_(std::make_unique<World>(loadField(defaultFieldPath()), worldOptions(options), seed)) {
  options_.robots = std::clamp(options_.robots, 1, 2);
  for (int i = 0; i < options_.robots; ++i) {
    world_->addRobot(i == 0 ? Uniform::Red : Uniform::Blue, i + 1, 0.0, 0.0, 0.0);
    engines_.push_back(std::make_unique<motion::MotionEngine>(world_->robotModel(), world_->motions(),
                                                              motion::MotionControlParameters{}));
  }
  lastX_.assign(static_cast<std::size_t>(options_.robots), 0.0);
  placeRobots(options_.slopeX - rng_.uniform(options_.nearMm, options_.farMm));
  giveBall(0);
}

TrapRail::~TrapRail() = default;

// The learner at learnerX facing +x; the partner (two robots) with its chest at slopeX facing -x.
void TrapRail::placeRobots(double learnerX) {
  for (int i = 0; i < options_.robots; ++i) {
    const bool learner = i == 0;
    world_->placeRobot(i, learner ? learnerX : options_.slopeX + kChestMm, 0.0, learner ? 0.0 : std::numbers::pi);
    world_->robot(i).angles = engines_[static_cast<std::size_t>(i)]->standPose();
  }
  standAll(4);
}

void TrapRail::giveBall(int robot) {
  const SimRobot& r = world_->robot(robot);
  world_->placeBall(r.x + std::cos(r.theta) * kBallAheadMm, r.y + std::sin(r.theta) * kBallAheadMm);
}

void TrapRail::standAll(int steps) {
  for (int s = 0; s < steps; ++s) physicsStep(-1, false);
}

// One 5 ms step: every robot's motion engine (`active` plays its keyframe request when trapping,
// the others stand), the world, then the rails and the slope on the ball.
void TrapRail::physicsStep(int active, bool trapping) {
  static const MotionRequest stand{};
  for (int i = 0; i < options_.robots; ++i) {
    auto& engine = *engines_[static_cast<std::size_t>(i)];
    SimRobot& r = world_->robot(i);
    motion::MotionOutput out;
    engine.step(i == active && trapping ? pending_ : stand, r.angles, out);
    hal::JointTargets t;
    t.angles = out.angles;
    t.stiffness = out.stiffness;
    if (out.motion >= 0) {
      const std::string& name = world_->motions().at(static_cast<std::size_t>(out.motion)).name;
      std::strncpy(t.motion.data(), name.c_str(), t.motion.size() - 1);
      t.motionStep = static_cast<std::uint16_t>(out.motionStep);
    }
    if (i == active) lastOut_ = out;
    world_->setTargets(i, t);
  }
  world_->step(kStepS);
  if (kickAtS_ >= 0.0 && world_->time() >= kickAtS_) launch();
  double vx = world_->ballVx(), vy = options_.rails ? 0.0 : world_->ballVy();
  if (options_.robots == 1 && world_->ballX() > options_.slopeX) {
    const double pull = kGravityMmS2 * std::sin(options_.slopeAngleDeg * std::numbers::pi / 180.0) * kRollingFactor;
    vx = (vx - pull * kStepS) * std::exp(-options_.slopeDampingPerS * kStepS);
    // The world stops a ball below 10 mm/s (it rests on carpet); on the slope it cannot rest, and
    // the slope's pull gets it past that speed within 10 ms, so the turn starts just above it.
    if (std::abs(vx) < kSlopeTurnMmS) vx = -kSlopeTurnMmS;
    vy *= std::exp(-options_.slopeDampingPerS * kStepS);
  }
  if (options_.rails) world_->placeBall(world_->ballX(), 0.0);
  world_->setBallVelocity(vx, vy);
}

void TrapRail::kick(int kicker) {
  const int receiver = partner(kicker);
  placeRobots(world_->robot(0).x);
  giveBall(kicker);
  kicker_ = kicker;
  restS_ = 0.0;
  kickAtS_ = world_->time() + (receiver == kicker ? 0.0 : options_.holdBeforeKickS);
  if (receiver == kicker) launch();
  lastX_[static_cast<std::size_t>(receiver)] = view(receiver).x;
  standAll(kStepsPerView);
}

void TrapRail::launch() {
  kickAtS_ = -1.0;
  const SimRobot& k = world_->robot(kicker_);
  double heading = k.theta;
  if (!options_.rails) heading += options_.kickDirectionSigmaDeg * std::numbers::pi / 180.0 * rng_.normal();
  const double speed = rng_.uniform(options_.kickMinMmS, options_.kickMaxMmS);
  world_->setBallVelocity(std::cos(heading) * speed, std::sin(heading) * speed);
}

double TrapRail::distance(int robot) const {
  const SimRobot& r = world_->robot(robot);
  const double ax = world_->ballX() - r.x, ay = world_->ballY() - r.y;
  return std::cos(r.theta) * ax + std::sin(r.theta) * ay - kChestMm;
}

double TrapRail::lateral(int robot) const {
  const SimRobot& r = world_->robot(robot);
  const double ax = world_->ballX() - r.x, ay = world_->ballY() - r.y;
  return -std::sin(r.theta) * ax + std::cos(r.theta) * ay;
}

// At ball height the robot's outline runs from kBallLevelFrontMm to its back, body-wide; Box2D
// keeps a polygon skin (2 linear slops, 10 mm) around it, hence the margin.
bool TrapRail::touching(int robot) const {
  const double radius = world_->field().ballDiameter / 2.0;
  const double ahead = distance(robot) + kChestMm, side = std::abs(lateral(robot));
  const double halfWidth = world_->robotModel().body.width / 2.0;
  return ahead <= World::kBallLevelFrontMm + radius + kContactMarginMm && ahead > -kChestMm &&
         side <= halfWidth + radius;
}

TrapView TrapRail::view(int receiver) {
  TrapView v;
  v.trueX = std::max(0.0, distance(receiver));
  const SimRobot& r = world_->robot(receiver);
  v.trueSpeed = -(std::cos(r.theta) * world_->ballVx() + std::sin(r.theta) * world_->ballVy());
  double factor = 1.0;
  if (receiver != partner(receiver)) {
    const SimRobot& p = world_->robot(partner(receiver));
    // The partner holds the ball: half hidden, it looks further than it is, by a different amount
    // from frame to frame (Fig. 4.7).
    if (std::hypot(world_->ballX() - p.x, world_->ballY() - p.y) < options_.hiddenWithinMm)
      factor = rng_.uniform(options_.hiddenFactorMin, options_.hiddenFactorMax);
  }
  const double sigma = options_.visionSigmaMm + options_.visionRelativeSigma * v.trueX;
  v.x = std::clamp(v.trueX * factor + sigma * rng_.normal(), 0.0, 2000.0);
  v.y = lateral(receiver) + options_.visionSigmaMm * rng_.normal();
  double& last = lastX_[static_cast<std::size_t>(receiver)];
  v.dx = std::clamp(v.x - last, -200.0, 200.0);
  last = v.x;
  return v;
}

TrapOutcome TrapRail::ready(int receiver) {
  for (int s = 0; s < kStepsPerView; ++s) {
    physicsStep(-1, false);
    if (touching(receiver)) return TrapOutcome::Collision;
  }
  const bool waiting = kickAtS_ >= 0.0 || world_->ballSpeed() > 0.0;
  restS_ = waiting ? 0.0 : restS_ + kStepsPerView * kStepS;
  const bool passed = distance(receiver) < -kChestMm;  // behind the robot (no rails only)
  return restS_ >= options_.restTimeoutS || passed ? TrapOutcome::Stopped : TrapOutcome::None;
}

double TrapRail::psdReading(int robot) { return std::max(50.0, world_->chestRangeMm(robot)) + rng_.normal(0.0, 5.0); }

TrapOutcome TrapRail::trap(int receiver) {
  for (const char* name : {"trap", "prejudge"}) {
    pending_ = keyframe(name);
    bool started = false;
    for (int s = 0; s < 200; ++s) {
      physicsStep(receiver, true);
      started = started || !lastOut_.motionFinished;
      if (started && lastOut_.motionFinished) break;
    }
  }
  // Judged twice: right after the pre-judgment and, the pose held, judgeWaitS later (a bounced
  // ball has rolled out of the PSD's near range by then).
  const bool first = psdReading(receiver) <= options_.heldPsdMm;
  const int waitSteps = static_cast<int>(std::lround(options_.judgeWaitS / kStepS));
  for (int s = 0; s < waitSteps; ++s) {
    world_->step(kStepS);
    if (options_.rails) {
      const double vx = world_->ballVx();
      world_->placeBall(world_->ballX(), 0.0);
      world_->setBallVelocity(vx, 0.0);
    }
  }
  const bool second = psdReading(receiver) <= options_.heldPsdMm;
  return first && second ? TrapOutcome::Held : TrapOutcome::Failed;
}

void TrapRail::fetch(int robot) {
  const SimRobot& r = world_->robot(robot);
  const double ballX = world_->ballX(), ballY = world_->ballY();
  const double target = options_.slopeX - rng_.uniform(options_.nearMm, options_.farMm);
  const double walk = std::hypot(ballX - r.x, ballY - r.y) + std::abs(ballX - target);
  fetchS_ += walk / options_.walkMmS + options_.fetchOverheadS;
  placeRobots(robot == 0 ? target : world_->robot(0).x);
  giveBall(robot);
}

}  // namespace trot::sim
