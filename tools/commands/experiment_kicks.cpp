// trot experiment kicks: every shot of the motion library, many times with noise, in a Box2D
// ball model; prints mean direction, spread and distance per shot and writes them as CSV.
//
// The model (the simulator's ball physics was not in git when this was written): a top-down
// Box2D world in centimetres without gravity. The ball is a dynamic circle (8 cm, 50 g) with
// rolling resistance (constant deceleration mu*g, mu = --rolling) and light damping. The shot's
// hitting surface is a kinematic flat face (width 2 x reach, rounded 1 cm ends) that, during the
// motion's contact phase, sweeps along the effect direction at the effect speed, starting one
// reach behind the contact point. Each try places the ball uniformly in the shot's area plus a
// Gaussian approach error, and perturbs the surface's speed and direction (servo and slip
// noise). The ball's direction is that of its whole displacement until it stops; a try counts
// as a hit when it lands within 20 degrees of the nominal direction.
#include <box2d/box2d.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>

#include "command_registry.hpp"
#include "trot/motion/motion_file.hpp"
#include "trot/motion/shot_selection.hpp"
#include "trot/util/rng.hpp"

namespace {
using namespace trot::motion;

struct Options {
  int trials = 200;
  std::uint64_t seed = 1;
  std::string csv;
  double approachSigmaMm = 10.0;
  double speedSigma = 0.08;      // relative
  double directionSigmaDeg = 4.0;
  double rolling = 0.06;         // rolling resistance coefficient
  std::string motionDir;
};

constexpr double kBallRadiusCm = 4.0;
constexpr double kBallMassKg = 0.05;
constexpr double kGravityCm = 981.0;
constexpr double kStepS = kMotionStepMs / 1000.0;
constexpr double kDeg = std::numbers::pi / 180.0;

struct Try {
  double directionRad = 0.0;
  double distanceMm = 0.0;
};

Try kick(const KeyframeMotion& m, double ballXmm, double ballYmm, double direction, double speedMmPerS,
         const Options& o) {
  b2World world(b2Vec2(0.0F, 0.0F));
  b2BodyDef ballDef;
  ballDef.type = b2_dynamicBody;
  ballDef.bullet = true;
  ballDef.position.Set(static_cast<float>(ballXmm / 10.0), static_cast<float>(ballYmm / 10.0));
  ballDef.linearDamping = 0.1F;
  b2Body* ball = world.CreateBody(&ballDef);
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(kBallRadiusCm);
  b2FixtureDef ballFixture;
  ballFixture.shape = &circle;
  ballFixture.density = static_cast<float>(kBallMassKg / (std::numbers::pi * kBallRadiusCm * kBallRadiusCm));
  ballFixture.friction = 0.3F;
  ballFixture.restitution = 0.0F;  // the surface carries the ball at its own speed
  ball->CreateFixture(&ballFixture);

  const double reachCm = m.effect.reachMm / 10.0;
  const b2Vec2 dir(static_cast<float>(std::cos(direction)), static_cast<float>(std::sin(direction)));
  const b2Vec2 point(m.effect.pointX / 10.0F, m.effect.pointY / 10.0F);
  b2BodyDef hitterDef;
  hitterDef.type = b2_kinematicBody;
  const float back = static_cast<float>(reachCm + kBallRadiusCm + 1.0);
  hitterDef.position = point - back * dir;
  hitterDef.angle = static_cast<float>(direction);
  b2Body* hitter = world.CreateBody(&hitterDef);
  b2PolygonShape face;
  face.SetAsBox(0.5F, static_cast<float>(reachCm));  // 1 cm thick, across the direction
  b2FixtureDef faceFixture;
  faceFixture.shape = &face;
  hitter->CreateFixture(&faceFixture);
  for (const float side : {-1.0F, 1.0F}) {
    b2CircleShape end;
    end.m_radius = 1.0F;
    end.m_p.Set(0.0F, side * static_cast<float>(reachCm));
    b2FixtureDef endFixture;
    endFixture.shape = &end;
    hitter->CreateFixture(&endFixture);
  }

  const b2Vec2 start = ball->GetPosition();
  const double deceleration = o.rolling * kGravityCm;
  const int contactSteps = m.contactLast - m.contactFirst + 1;
  for (int step = 0; step < 4000; ++step) {
    hitter->SetLinearVelocity(step < contactSteps ? static_cast<float>(speedMmPerS / 10.0) * dir : b2Vec2(0, 0));
    // Rolling resistance: a constant deceleration against the motion until the ball stops.
    b2Vec2 v = ball->GetLinearVelocity();
    const double speed = v.Length();
    if (speed > 0.0) {
      const double dv = std::min(speed, deceleration * kStepS);
      v *= static_cast<float>((speed - dv) / speed);
      ball->SetLinearVelocity(v);
    }
    world.Step(static_cast<float>(kStepS), 8, 3);
    if (step > contactSteps && ball->GetLinearVelocity().Length() < 0.5F) break;
  }
  const b2Vec2 moved = ball->GetPosition() - start;
  return {std::atan2(moved.y, moved.x), 10.0 * moved.Length()};
}

struct Row {
  std::string name;
  std::string area;
  double nominalDeg = 0.0;
  double meanDeg = 0.0;
  double spreadDeg = 0.0;
  double distanceMm = 0.0;
  double hitRate = 0.0;
};

Row runShot(const KeyframeMotion& m, const Options& o, trot::Rng& rng) {
  Row row;
  row.name = m.name;
  row.area = m.isAreaShot ? std::string(areaName(m.area)) : "-";
  const double nominal = m.effect.directionRad;
  row.nominalDeg = nominal / kDeg;
  double sumSin = 0.0;
  double sumCos = 0.0;
  double sumDistance = 0.0;
  int hits = 0;
  std::vector<double> errors;
  for (int t = 0; t < o.trials; ++t) {
    double x = m.effect.pointX;
    double y = m.effect.pointY;
    if (m.isAreaShot) {
      const AreaBounds b = areaBounds(m.area);
      x = rng.uniform(b.minX, b.maxX);
      y = rng.uniform(b.minY, b.maxY);
    } else {
      x += rng.uniform(-25.0, 25.0);
      y += rng.uniform(-25.0, 25.0);
    }
    x += o.approachSigmaMm * rng.normal();
    y += o.approachSigmaMm * rng.normal();
    const double direction = nominal + o.directionSigmaDeg * kDeg * rng.normal();
    const double speed = m.effect.speedMmPerS * std::max(0.2, 1.0 + o.speedSigma * rng.normal());
    const Try r = kick(m, x, y, direction, speed, o);
    const double error = std::remainder(r.directionRad - nominal, 2 * std::numbers::pi);
    if (r.distanceMm > 100.0 && std::abs(error) <= 20.0 * kDeg) ++hits;
    sumSin += std::sin(error);
    sumCos += std::cos(error);
    sumDistance += r.distanceMm;
    errors.push_back(error);
  }
  const double meanError = std::atan2(sumSin, sumCos);
  double var = 0.0;
  for (const double e : errors) var += std::pow(std::remainder(e - meanError, 2 * std::numbers::pi), 2);
  row.meanDeg = (nominal + meanError) / kDeg;
  row.spreadDeg = std::sqrt(var / std::max(1, o.trials - 1)) / kDeg;
  row.distanceMm = sumDistance / o.trials;
  row.hitRate = static_cast<double>(hits) / o.trials;
  return row;
}

void run(const Options& o) {
  const RobotModel model = loadRobotModel(defaultRobotModelPath());
  const MotionLibrary library = loadMotionLibrary(o.motionDir.empty() ? defaultMotionDir() : o.motionDir, model);
  trot::Rng rng = trot::Rng::stream(o.seed, 0x6b69636b);  // "kick"
  std::vector<Row> rows;
  for (const auto& m : library.motions())
    if (m.category == MotionCategory::Shot) rows.push_back(runShot(m, o, rng));
  std::cout << "| shot | area | nominal deg | mean deg | spread deg | distance mm | within 20 deg |\n"
            << "| --- | --- | ---: | ---: | ---: | ---: | ---: |\n";
  int failing = 0;
  for (const Row& r : rows) {
    std::cout << std::fixed << std::setprecision(1) << "| " << r.name << " | " << r.area << " | " << r.nominalDeg
              << " | " << r.meanDeg << " | " << r.spreadDeg << " | " << std::setprecision(0) << r.distanceMm
              << " | " << std::setprecision(1) << 100.0 * r.hitRate << " % |\n";
    if (r.hitRate < 0.8) ++failing;
  }
  std::cout << rows.size() << " shots x " << o.trials << " tries, seed " << o.seed << "; below 80 %: " << failing
            << "\n";
  if (!o.csv.empty()) {
    std::ofstream csv(o.csv);
    if (!csv) throw std::runtime_error(o.csv + ": cannot write");
    csv << "shot,area,nominal_deg,mean_deg,spread_deg,distance_mm,hit_rate\n";
    for (const Row& r : rows)
      csv << r.name << "," << r.area << "," << r.nominalDeg << "," << r.meanDeg << "," << r.spreadDeg << ","
          << r.distanceMm << "," << r.hitRate << "\n";
  }
  trot::tools::exitCode() = failing == 0 ? 0 : 1;
}

void setup(CLI::App& root) {
  auto o = std::make_shared<Options>();
  auto& group = trot::tools::subcommandGroup(root, "experiment", "experiments that produce the READMEs' figures");
  auto* cmd = group.add_subcommand("kicks", "every shot many times with noise in a Box2D ball model: direction, spread, distance");
  cmd->add_option("--trials", o->trials, "tries per shot")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", o->seed, "random seed");
  cmd->add_option("--csv", o->csv, "also write the table as CSV");
  cmd->add_option("--approach-sigma", o->approachSigmaMm, "mm, Gaussian error of the ball's place beyond its area");
  cmd->add_option("--speed-sigma", o->speedSigma, "relative Gaussian error of the surface speed");
  cmd->add_option("--direction-sigma", o->directionSigmaDeg, "deg, Gaussian error of the surface direction");
  cmd->add_option("--rolling", o->rolling, "rolling resistance coefficient of the carpet")->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--dir", o->motionDir, "folder of *.motion files (default: data/motions)");
  cmd->callback([o] {
    try {
      run(*o);
    } catch (const std::exception& e) {
      std::cerr << "trot experiment kicks: " << e.what() << "\n";
      trot::tools::exitCode() = 2;
    }
  });
}
}  // namespace

TROT_COMMAND("experiment-kicks", setup);
