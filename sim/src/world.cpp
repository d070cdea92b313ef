#include "trot/sim/world.hpp"

#include <box2d/box2d.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string_view>
#include <utility>

namespace trot::sim {
namespace {
constexpr double kM = 0.001;  // Box2D works in metres; the world in millimetres
constexpr double kStanceToleranceMm = 2.0;
constexpr double kBallMinSpeedMmS = 10.0;
// Collision categories: goal walls, robot trunks, robots at ball height, the ball.
constexpr std::uint16_t kWallBits = 0x1, kTrunkBits = 0x2, kBallLevelBits = 0x4, kBallBits = 0x8;

std::string_view motionName(const std::array<char, 32>& name) {
  return {name.data(), strnlen(name.data(), name.size())};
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
    : field_(field),
      options_(std::move(options)),
      model_(motion::loadRobotModel(options_.robotFile.empty() ? motion::defaultRobotModelPath() : options_.robotFile)),
      library_(motion::loadMotionLibrary(options_.motionDir.empty() ? motion::defaultMotionDir() : options_.motionDir,
                                         model_)),
      rng_(Rng::stream(seed, 0x574F524C44)),
      physics_(std::make_unique<b2World>(b2Vec2(0.0F, 0.0F))),
      sound_(field_, options_.sound, seed) {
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
  fixture.filter.categoryBits = kBallBits;
  fixture.filter.maskBits = kWallBits | kBallLevelBits;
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
  // Two outlines: the trunk (the model's body, 30 x 18 cm) meets other robots and the goals; at
  // ball height only the legs and the belly behind the front legs stop the ball, so a ball can
  // sit under the chin in front of the paws (the shots' near areas start at x = 140 mm).
  const double halfLength = model_.body.length / 2.0, halfWidth = model_.body.width / 2.0;
  b2PolygonShape shape;
  shape.SetAsBox(static_cast<float>(halfLength * kM), static_cast<float>(halfWidth * kM));
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.density = static_cast<float>(model_.body.massG / 1000.0 / (4.0 * halfLength * halfWidth * kM * kM));
  fixture.friction = 0.3F;
  fixture.restitution = 0.2F;
  fixture.filter.categoryBits = kTrunkBits;
  fixture.filter.maskBits = kWallBits | kTrunkBits;
  r.body->CreateFixture(&fixture);
  b2PolygonShape low;
  const double lowFront = World::kBallLevelFrontMm, lowBack = -halfLength;
  low.SetAsBox(static_cast<float>((lowFront - lowBack) / 2.0 * kM), static_cast<float>(halfWidth * kM),
               b2Vec2(static_cast<float>((lowFront + lowBack) / 2.0 * kM), 0.0F), 0.0F);
  b2FixtureDef lowFixture;
  lowFixture.shape = &low;
  lowFixture.density = 0.0F;
  lowFixture.friction = 0.3F;
  lowFixture.restitution = 0.2F;
  lowFixture.filter.categoryBits = kBallLevelBits;
  lowFixture.filter.maskBits = kBallBits;
  r.body->CreateFixture(&lowFixture);
  r.x = x;
  r.y = y;
  r.theta = theta;
  return index;
}

double World::ballX() const { return ball_->GetPosition().x / kM; }
double World::ballY() const { return ball_->GetPosition().y / kM; }
double World::ballSpeed() const { return ball_->GetLinearVelocity().Length() / kM; }
double World::ballVx() const { return ball_->GetLinearVelocity().x / kM; }
double World::ballVy() const { return ball_->GetLinearVelocity().y / kM; }

void World::placeBall(double x, double y) {
  ball_->SetTransform(b2Vec2(static_cast<float>(x * kM), static_cast<float>(y * kM)), 0.0F);
  ball_->SetLinearVelocity(b2Vec2(0.0F, 0.0F));
  ball_->SetAngularVelocity(0.0F);
}

void World::setBallVelocity(double vx, double vy) {
  ball_->SetLinearVelocity(b2Vec2(static_cast<float>(vx * kM), static_cast<float>(vy * kM)));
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

namespace {
// Each foot's height above the plane through the four feet's front/hind and left/right means
// (body frame). In a trot each of those means holds one stance and one swing foot, so the plane
// is parallel to the ground: the stance feet are the lowest above it, a swing foot higher by its
// lift. Raw body-frame heights would mix in the body's pitch (the hind legs stand 8 mm longer).
std::array<double, hal::kLegCount> clearances(const std::array<std::array<double, 3>, hal::kLegCount>& f) {
  // Leg order LF, RF, LH, RH (motion::legIndex).
  const double frontZ = (f[0][2] + f[1][2]) / 2.0, hindZ = (f[2][2] + f[3][2]) / 2.0;
  const double frontX = (f[0][0] + f[1][0]) / 2.0, hindX = (f[2][0] + f[3][0]) / 2.0;
  const double leftZ = (f[0][2] + f[2][2]) / 2.0, rightZ = (f[1][2] + f[3][2]) / 2.0;
  const double leftY = (f[0][1] + f[2][1]) / 2.0, rightY = (f[1][1] + f[3][1]) / 2.0;
  const double dzdx = (frontZ - hindZ) / std::max(1.0, frontX - hindX);
  const double dzdy = (leftZ - rightZ) / std::max(1.0, leftY - rightY);
  double mx = 0, my = 0, mz = 0;
  for (const auto& p : f) mx += p[0] / 4.0, my += p[1] / 4.0, mz += p[2] / 4.0;
  std::array<double, hal::kLegCount> out{};
  for (std::size_t l = 0; l < hal::kLegCount; ++l)
    out[l] = f[l][2] - (mz + dzdx * (f[l][0] - mx) + dzdy * (f[l][1] - my));
  return out;
}
}  // namespace

void World::legOdometry(SimRobot& r, double dt) {
  std::array<std::array<double, 3>, hal::kLegCount> feet{};
  for (motion::Leg leg : motion::kLegs) {
    const Eigen::Vector3d f = motion::footPosition(model_, leg, r.angles);
    feet[motion::legIndex(leg)] = {f.x(), f.y(), f.z()};
  }
  double minZ = 1e9;
  for (const auto& f : feet) minZ = std::min(minZ, f[2]);
  // A foot is on the carpet when it is within the tolerance of the lowest, now and one step ago
  // (a foot that has just landed pushes from the next step on).
  const auto clear = clearances(feet);
  const auto prevClear = clearances(r.feet);
  const double lowest = *std::min_element(clear.begin(), clear.end());
  const double prevLowest = *std::min_element(prevClear.begin(), prevClear.end());
  std::array<bool, hal::kLegCount> stance{};
  double cx = 0, cy = 0, px = 0, py = 0, heightSum = 0;
  int n = 0;
  for (std::size_t l = 0; l < hal::kLegCount; ++l) {
    stance[l] =
        clear[l] <= lowest + kStanceToleranceMm && r.feetValid && prevClear[l] <= prevLowest + kStanceToleranceMm;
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
  r.body->SetLinearVelocity(
      b2Vec2(static_cast<float>((c * dx - s * dy) * kM / dt), static_cast<float>((s * dx + c * dy) * kM / dt)));
  r.body->SetAngularVelocity(static_cast<float>(dtheta / dt));
}

bool World::tooFastToHold(const SimRobot& r) const {
  if (options_.holdMaxSpeedMmS <= 0.0) return false;
  const b2Vec2 relative = ball_->GetLinearVelocity() - r.body->GetLinearVelocity();
  return relative.Length() / kM > options_.holdMaxSpeedMmS;
}

void World::applyBallEffect(SimRobot& r, int index) {
  const std::string_view name = motionName(r.targets.motion);
  const std::uint16_t stepNo = r.targets.motionStep;
  // A motion starts when its name appears or its step runs back: its effect is in the robot's
  // frame at that moment (motion_file.hpp).
  if (name != motionName(r.lastMotion) || stepNo < r.lastMotionStep || name.empty()) {
    r.motionStartX = r.x;
    r.motionStartY = r.y;
    r.motionStartTheta = r.theta;
    r.kickDone = false;
    r.holding = false;
  }
  r.lastMotion = r.targets.motion;
  r.lastMotionStep = stepNo;
  if (name.empty()) return;
  const motion::BallEffectQuery q = library_.ballEffect(name, stepNo);
  if (!q.known || !q.inContact) {
    r.holding = false;
    return;
  }
  const motion::BallEffect& e = q.effect;
  const double c = std::cos(r.motionStartTheta), s = std::sin(r.motionStartTheta);
  const double px = r.motionStartX + c * e.pointX - s * e.pointY;
  const double py = r.motionStartY + s * e.pointX + c * e.pointY;
  const bool inReach = std::hypot(ballX() - px, ballY() - py) <= e.reachMm;
  if (e.speedMmPerS <= 0.0F) {
    // Held (trap, catch, saves): the ball stops and stays while the contact phase lasts.
    if (!r.holding && (!inReach || r.kickDone)) return;
    if (!r.holding && tooFastToHold(r)) {
      r.kickDone = true;  // it bounces off: this motion has missed it
      return;
    }
    if (!r.holding) {
      if (lastTouch_ != index) ++r.touches;
      lastTouch_ = index;
    }
    r.holding = true;
    ball_->SetLinearVelocity(r.body->GetLinearVelocity());
    return;
  }
  if (r.kickDone || !inReach) return;
  r.kickDone = true;
  ++r.kicks;
  lastTouch_ = index;
  const double heading = r.motionStartTheta + e.directionRad + options_.kickDirectionSigmaRad * rng_.normal();
  const double speed = e.speedMmPerS * std::max(0.0, 1.0 + options_.kickSpeedSigma * rng_.normal());
  ball_->SetLinearVelocity(
      b2Vec2(static_cast<float>(std::cos(heading) * speed * kM), static_cast<float>(std::sin(heading) * speed * kM)));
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
    for (b2ContactEdge* edge = r.body->GetContactList(); edge != nullptr; edge = edge->next) {
      if (edge->other != ball_ && edge->other->GetType() == b2_dynamicBody && edge->contact->IsTouching()) {
        ++r.robotContactSteps;
        break;
      }
    }
  }
  time_ += dt;
  sound_.advance(time_);
}

// The beam sees an object when any part of it is inside the cone, not only its centre: a ball
// held beside the chest still reflects the beam's edge.
double World::chestRangeMm(int i) const {
  constexpr double kHalfConeRad = 0.15;
  const SimRobot& r = robot(i);
  double nearest = kChestPsdMaxMm;
  auto consider = [&](double x, double y, double radius) {
    const double dx = x - r.x, dy = y - r.y;
    const double distance = std::hypot(dx, dy);
    const double bearing = std::remainder(std::atan2(dy, dx) - r.theta, 2.0 * 3.14159265358979);
    const double halfWidth = distance > radius ? std::asin(radius / distance) : kHalfConeRad;
    if (std::abs(bearing) < kHalfConeRad + halfWidth) nearest = std::min(nearest, distance - radius - 150.0);
  };
  consider(ballX(), ballY(), field_.ballDiameter / 2.0);
  for (int j = 0; j < robotCount_; ++j)
    if (j != i && !robot(j).removed) consider(robot(j).x, robot(j).y, 90.0);
  return nearest;
}

CameraView World::camera(int i) const {
  const SimRobot& r = robot(i);
  motion::BodyPose pose;
  pose.pitch = r.bodyPitch;
  pose.height = r.fallen ? 60.0 : r.bodyHeight;
  Eigen::Isometry3d body = Eigen::Translation3d(r.x, r.y, 0.0) * Eigen::AngleAxisd(r.theta, Eigen::Vector3d::UnitZ()) *
                           motion::bodyInGround(pose);
  if (r.fallen) body.rotate(Eigen::AngleAxisd(1.4, Eigen::Vector3d::UnitX()));  // lying on its side
  const Eigen::Isometry3d cam = body * motion::cameraInBody(model_, r.angles);
  CameraView view;
  view.position = {cam.translation().x(), cam.translation().y(), std::max(30.0, cam.translation().z())};
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) view.rotation[static_cast<std::size_t>(3 * row + col)] = cam.linear()(row, col);
  view.width = model_.camera.width;
  view.height = model_.camera.height;
  view.fovX = model_.camera.fovX;
  view.fovY = model_.camera.fovY;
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
