#include "trot/sim/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "body_kinematics.hpp"
#include "trot/sim/ball_effects.hpp"

namespace trot::sim {
namespace {
constexpr double kM = 0.001;  // Box2D works in metres; the world in millimetres
constexpr double kStanceToleranceMm = 10.0;
constexpr double kBallMinSpeedMmS = 10.0;

std::string_view motionName(const hal::JointTargets& t) {
  return {t.motion.data(), strnlen(t.motion.data(), t.motion.size())};
}

b2Body* staticBox(b2World& world, double cx, double cy, double hx, double hy) {
  b2BodyDef def;
  def.position.Set(static_cast<float>(cx * kM), static_cast<float>(cy * kM));
  b2Body* body = world.CreateBody(&def);
  b2PolygonShape shape;
  shape.SetAsBox(static_cast<float>(hx * kM), static_cast<float>(hy * kM));
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.friction = 0.2F;
  body->CreateFixture(&fixture);
  return body;
}
}  // namespace

World::World(const FieldModel& field, WorldOptions options, std::uint64_t seed)
    : field_(field), options_(options), rng_(Rng::stream(seed, 0x574F524C44)),
      physics_(std::make_unique<b2World>(b2Vec2(0.0F, 0.0F))) {
  for (const auto& goal : field_.goals) {
    const double out = goal.x > 0 ? 1.0 : -1.0;
    const double wall = 20.0;
    staticBox(*physics_, goal.x + out * (goal.depth + wall / 2.0), 0.0, wall / 2.0, goal.width / 2.0 + wall);
    for (double side : {-1.0, 1.0})
      staticBox(*physics_, goal.x + out * goal.depth / 2.0, side * (goal.width / 2.0 + wall / 2.0), goal.depth / 2.0,
                wall / 2.0);
  }
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.bullet = true;
  def.linearDamping = static_cast<float>(options_.ballDamping);
  ball_ = physics_->CreateBody(&def);
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(field_.ballDiameter / 2.0 * kM);
  b2FixtureDef fixture;
  fixture.shape = &circle;
  const double area = 3.14159265358979 * circle.m_radius * circle.m_radius;
  fixture.density = static_cast<float>(field_.ballMassG / 1000.0 / area);
  fixture.restitution = static_cast<float>(options_.ballRestitution);
  fixture.restitutionThreshold = 0.05F;
  fixture.friction = 0.1F;
  ball_->CreateFixture(&fixture);
}

World::~World() = default;

int World::addRobot(Uniform team, int player, double x, double y, double theta) {
  if (robotCount_ >= static_cast<int>(robots_.size())) return -1;
  const int index = robotCount_++;
  SimRobot& r = robot(index);
  r = SimRobot{};
  r.team = team;
  r.player = player;
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(static_cast<float>(x * kM), static_cast<float>(y * kM));
  def.angle = static_cast<float>(theta);
  r.body = physics_->CreateBody(&def);
  b2PolygonShape shape;
  shape.SetAsBox(0.15F, 0.09F);  // the ERS-7 body, 30 x 18 cm
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.density = 30.0F;  // about 1.6 kg
  fixture.friction = 0.3F;
  fixture.restitution = 0.2F;
  r.body->CreateFixture(&fixture);
  r.x = x;
  r.y = y;
  r.theta = theta;
  return index;
}

double World::ballX() const { return ball_->GetPosition().x / kM; }
double World::ballY() const { return ball_->GetPosition().y / kM; }
double World::ballSpeed() const { return ball_->GetLinearVelocity().Length() / kM; }

void World::placeBall(double x, double y) {
  ball_->SetTransform(b2Vec2(static_cast<float>(x * kM), static_cast<float>(y * kM)), 0.0F);
  ball_->SetLinearVelocity(b2Vec2(0.0F, 0.0F));
  ball_->SetAngularVelocity(0.0F);
}

void World::placeRobot(int i, double x, double y, double theta) {
  SimRobot& r = robot(i);
  r.body->SetTransform(b2Vec2(static_cast<float>(x * kM), static_cast<float>(y * kM)), static_cast<float>(theta));
  r.body->SetLinearVelocity(b2Vec2(0.0F, 0.0F));
  r.x = x;
  r.y = y;
  r.theta = theta;
  r.feetValid = false;
}

void World::setRemoved(int i, bool removed) {
  SimRobot& r = robot(i);
  r.removed = removed;
  r.body->SetEnabled(!removed);
  r.feetValid = false;
}

void World::legOdometry(SimRobot& r, double dt) {
  const auto feet = footPositions(r.angles);
  double minZ = 1e9;
  for (const auto& f : feet) minZ = std::min(minZ, f[2]);
  std::array<bool, hal::kLegCount> stance{};
  double prevMinZ = 1e9;
  for (const auto& f : r.feet) prevMinZ = std::min(prevMinZ, f[2]);
  double cx = 0, cy = 0, px = 0, py = 0, heightSum = 0;
  int n = 0;
  for (std::size_t l = 0; l < hal::kLegCount; ++l) {
    stance[l] = feet[l][2] <= minZ + kStanceToleranceMm && r.feetValid && r.feet[l][2] <= prevMinZ + kStanceToleranceMm;
    if (!stance[l]) continue;
    cx += feet[l][0], cy += feet[l][1], px += r.feet[l][0], py += r.feet[l][1], heightSum += feet[l][2];
    ++n;
  }
  double dx = 0.0, dy = 0.0, dtheta = 0.0;
  if (n >= 2) {
    cx /= n, cy /= n, px /= n, py /= n;
    double cross = 0.0, dot = 0.0;
    for (std::size_t l = 0; l < hal::kLegCount; ++l) {
      if (!stance[l]) continue;
      const double ax = r.feet[l][0] - px, ay = r.feet[l][1] - py, bx = feet[l][0] - cx, by = feet[l][1] - cy;
      cross += ax * by - ay * bx;
      dot += ax * bx + ay * by;
    }
    // Stance feet stay on the carpet: when they move back in the body frame the body goes forward.
    const double keep = 1.0 - options_.slip;
    dx = -(cx - px) * keep * (1.0 + options_.gaitNoise * rng_.normal());
    dy = -(cy - py) * keep * (1.0 + options_.gaitNoise * rng_.normal());
    dtheta = -std::atan2(cross, dot) * keep * (1.0 + options_.gaitNoise * rng_.normal());
    r.bodyHeight = -heightSum / n;
  } else {
    r.bodyHeight = -minZ;
  }
  const double front = (feet[0][2] + feet[1][2]) / 2.0, hind = (feet[2][2] + feet[3][2]) / 2.0;
  const double frontX = (feet[0][0] + feet[1][0]) / 2.0, hindX = (feet[2][0] + feet[3][0]) / 2.0;
  r.bodyPitch = std::atan2(front - hind, std::max(1.0, frontX - hindX));
  r.feet = feet;
  r.feetValid = true;
  const double c = std::cos(r.theta), s = std::sin(r.theta);
  r.body->SetLinearVelocity(b2Vec2(static_cast<float>((c * dx - s * dy) * kM / dt), static_cast<float>((s * dx + c * dy) * kM / dt)));
  r.body->SetAngularVelocity(static_cast<float>(dtheta / dt));
}

void World::applyBallEffect(SimRobot& r, int index) {
  const BallEffect* effect = findBallEffect(motionName(r.targets));
  const std::uint16_t stepNo = r.targets.motionStep;
  if (effect == nullptr || stepNo < effect->firstStep) {
    r.kickDone = false;
    return;
  }
  if (r.kickDone || stepNo > effect->lastStep) return;
  const double c = std::cos(r.theta), s = std::sin(r.theta);
  const double px = r.x + c * effect->pointX - s * effect->pointY, py = r.y + s * effect->pointX + c * effect->pointY;
  if (std::hypot(ballX() - px, ballY() - py) > effect->reachMm + field_.ballDiameter / 2.0) return;
  r.kickDone = true;
  ++r.kicks;
  lastTouch_ = index;
  const double heading = r.theta + effect->directionDeg * 3.14159265358979 / 180.0 + 0.05 * rng_.normal();
  const double speed = effect->speedMmS * (1.0 + 0.1 * rng_.normal());
  ball_->SetLinearVelocity(b2Vec2(static_cast<float>(std::cos(heading) * speed * kM), static_cast<float>(std::sin(heading) * speed * kM)));
}

void World::step(double dt) {
  const double alpha = 1.0 - std::exp(-dt / options_.servoTimeConstantS);
  for (int i = 0; i < robotCount_; ++i) {
    SimRobot& r = robot(i);
    for (std::size_t j = 0; j < hal::kJointCount; ++j) {
      if (r.jointStuck[j]) continue;
      const float stiffness = std::clamp(r.targets.stiffness[j], 0.0F, 1.0F);
      r.angles[j] += static_cast<float>(alpha) * stiffness * (r.targets.angles[j] - r.angles[j]);
    }
    if (r.removed) continue;
    if (r.fallen) {
      r.body->SetLinearVelocity(b2Vec2(0.0F, 0.0F));
      r.body->SetAngularVelocity(0.0F);
      r.feetValid = false;
      continue;
    }
    legOdometry(r, dt);
    applyBallEffect(r, i);
  }
  physics_->Step(static_cast<float>(dt), 8, 3);
  if (ballSpeed() < kBallMinSpeedMmS) ball_->SetLinearVelocity(b2Vec2(0.0F, 0.0F));
  for (int i = 0; i < robotCount_; ++i) {
    SimRobot& r = robot(i);
    if (r.removed) continue;
    const b2Vec2 p = r.body->GetPosition();
    const double nx = p.x / kM, ny = p.y / kM;
    r.distanceMm += std::hypot(nx - r.x, ny - r.y);
    r.x = nx;
    r.y = ny;
    r.theta = std::remainder(static_cast<double>(r.body->GetAngle()), 2.0 * 3.14159265358979);
    for (b2ContactEdge* edge = r.body->GetContactList(); edge != nullptr; edge = edge->next) {
      if (edge->other == ball_ && edge->contact->IsTouching()) {
        if (lastTouch_ != i) ++r.touches;
        lastTouch_ = i;
      }
    }
  }
  time_ += dt;
}

CameraView World::camera(int i) const {
  const SimRobot& r = robot(i);
  Vec3 position{};
  Mat3 rotation{};
  cameraInBody(r.angles, position, rotation);
  Mat3 body = multiply(rotZ(r.theta), rotY(r.bodyPitch));
  if (r.fallen) body = multiply(body, rotX(1.4));  // lying on its side
  const Vec3 p = sim::apply(body, position);
  CameraView view;
  view.position = {r.x + p[0], r.y + p[1], std::max(30.0, (r.fallen ? 60.0 : r.bodyHeight) + p[2])};
  view.rotation = multiply(body, rotation);
  return view;
}

const Scene& World::scene(int viewer) {
  scene_.ballX = ballX();
  scene_.ballY = ballY();
  scene_.skipRobot = viewer;
  for (std::size_t i = 0; i < scene_.robots.size(); ++i) {
    auto& s = scene_.robots[i];
    if (static_cast<int>(i) >= robotCount_) {
      s.present = false;
      continue;
    }
    const SimRobot& r = robots_[i];
    s = SceneRobot{r.x, r.y, r.theta, r.team, !r.removed};
  }
  return scene_;
}

}  // namespace trot::sim
