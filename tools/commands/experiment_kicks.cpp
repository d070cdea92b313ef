// trot experiment kicks: every shot of the motion library, many times with noise, in the
// simulator's world (sim::World); prints mean direction, spread and distance per shot and writes
// them as CSV.
//
// Each try is one robot of a sim::World standing on the carpet and the ball at rest in front of
// it: uniformly in the shot's area (robot frame) for the 30 area shots, within 25 mm of the
// effect's contact point for the others, plus a Gaussian approach error. The motion library's
// MotionEngine then plays the shot exactly as the firmware's motion loop does, one 5 ms step at a
// time; its joint targets (with the playing motion's name and step) go through the world's servo
// lag, its legs move the body by leg odometry (with the world's slip and gait noise), the body's
// outline collides with the ball, and the world applies the motion's ball effect (contact phase,
// point, reach, direction, speed, with the world's direction and speed noise) when the ball lies
// within reach. The ball then rolls on the carpet until it stops. A try counts as a hit when the
// ball's whole displacement is longer than 100 mm and points within 20 degrees of the shot's
// nominal direction (relative to the robot's heading at the motion's start).
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>

#include "command_registry.hpp"
#include "trot/motion/motion_engine.hpp"
#include "trot/motion/motion_file.hpp"
#include "trot/motion/shot_selection.hpp"
#include "trot/sim/world.hpp"
#include "trot/util/rng.hpp"

namespace {
using namespace trot::motion;

struct Options {
  int trials = 200;
  std::uint64_t seed = 1;
  std::string csv;
  double approachSigmaMm = 10.0;
  double speedSigma = 0.1;         // relative, the world's kick speed noise
  double directionSigmaDeg = 2.9;  // the world's kick direction noise
  double slip = 0.1;
  double gaitNoise = 0.1;
  std::string motionDir;
  std::string only;     // one shot by name (empty: all)
  bool misses = false;  // print every miss
};

constexpr double kStepS = kMotionStepMs / 1000.0;
constexpr double kDeg = std::numbers::pi / 180.0;
// Where the robot stands: far from both goals, so no shot meets a wall.
constexpr double kRobotX = -1500.0;
constexpr double kRobotY = 1500.0;
constexpr int kSettleSteps = 60;
constexpr int kMaxRollSteps = 6000;

struct Try {
  double directionRad = 0.0;
  double distanceMm = 0.0;
  bool touched = false;                                    // the ball effect fired
  double robotDx = 0.0, robotDy = 0.0, robotDtheta = 0.0;  // where the body went during the motion
};

class Bench {
 public:
  explicit Bench(const Options& o) : world_(trot::loadField(trot::defaultFieldPath()), worldOptions(o), o.seed) {
    robot_ = world_.addRobot(trot::sim::Uniform::Red, 1, kRobotX, kRobotY, 0.0);
  }
  const trot::sim::World& world() const { return world_; }

  Try kick(const KeyframeMotion& m, double ballX, double ballY) {
    MotionEngine engine(world_.robotModel(), world_.motions(), MotionControlParameters{});
    auto& r = world_.robot(robot_);
    r.angles = engine.standPose();
    r.kicks = 0;
    world_.placeRobot(robot_, kRobotX, kRobotY, 0.0);
    world_.placeBall(kRobotX + ballX, kRobotY + ballY);
    trot::MotionRequest stand;
    stand.kind = trot::MotionKind::Stand;
    trot::MotionRequest shot;
    shot.kind = trot::MotionKind::Keyframe;
    std::strncpy(shot.motion.data(), m.name.c_str(), shot.motion.size() - 1);
    MotionOutput out;
    const double bx = world_.ballX(), by = world_.ballY();
    bool started = false;
    for (int step = 0; step < kSettleSteps + m.totalSteps + 400; ++step) {
      const bool settling = step < kSettleSteps;
      engine.step(settling ? stand : shot, r.angles, out);
      trot::hal::JointTargets t;
      t.angles = out.angles;
      t.stiffness = out.stiffness;
      if (out.motion >= 0) {
        const std::string& name = world_.motions().at(static_cast<std::size_t>(out.motion)).name;
        std::strncpy(t.motion.data(), name.c_str(), t.motion.size() - 1);
        t.motionStep = static_cast<std::uint16_t>(out.motionStep);
        started = true;
      }
      world_.setTargets(robot_, t);
      world_.step(kStepS);
      if (settling) world_.placeBall(bx, by);  // the ball waits, at rest, for the shot
      if (started && out.motionFinished) break;
    }
    for (int step = 0; step < kMaxRollSteps && world_.ballSpeed() > 0.0; ++step) world_.step(kStepS);
    Try t;
    t.directionRad = std::atan2(world_.ballY() - by, world_.ballX() - bx);
    t.distanceMm = std::hypot(world_.ballX() - bx, world_.ballY() - by);
    t.touched = r.kicks > 0;
    t.robotDx = r.x - kRobotX;
    t.robotDy = r.y - kRobotY;
    t.robotDtheta = r.theta;
    return t;
  }

 private:
  static trot::sim::WorldOptions worldOptions(const Options& o) {
    trot::sim::WorldOptions w;
    w.slip = o.slip;
    w.gaitNoise = o.gaitNoise;
    w.kickDirectionSigmaRad = o.directionSigmaDeg * kDeg;
    w.kickSpeedSigma = o.speedSigma;
    w.motionDir = o.motionDir;
    return w;
  }
  trot::sim::World world_;
  int robot_ = 0;
};

struct Row {
  std::string name;
  std::string area;
  double nominalDeg = 0.0;
  double meanDeg = 0.0;
  double spreadDeg = 0.0;
  double distanceMm = 0.0;
  double touchRate = 0.0;
  double hitRate = 0.0;
};

Row runShot(Bench& bench, const KeyframeMotion& m, const Options& o, trot::Rng& rng) {
  Row row;
  row.name = m.name;
  row.area = m.isAreaShot ? std::string(areaName(m.area)) : "-";
  const double nominal = m.effect.directionRad;
  row.nominalDeg = nominal / kDeg;
  double sumSin = 0.0;
  double sumCos = 0.0;
  double sumDistance = 0.0;
  int hits = 0;
  int touches = 0;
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
    const Try r = bench.kick(m, x, y);
    const double error = std::remainder(r.directionRad - nominal, 2 * std::numbers::pi);
    const bool hit = r.distanceMm > 100.0 && std::abs(error) <= 20.0 * kDeg;
    if (hit) ++hits;
    if (!hit && o.misses)
      std::cout << m.name << " miss: ball (" << std::lround(x) << ", " << std::lround(y) << ") touched " << r.touched
                << " error " << std::lround(error / kDeg) << " deg, distance " << std::lround(r.distanceMm)
                << " mm; body moved (" << std::lround(r.robotDx) << ", " << std::lround(r.robotDy) << ") mm "
                << std::lround(r.robotDtheta / kDeg) << " deg\n";
    touches += r.touched ? 1 : 0;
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
  row.touchRate = static_cast<double>(touches) / o.trials;
  row.hitRate = static_cast<double>(hits) / o.trials;
  return row;
}

void run(const Options& o) {
  Bench bench(o);
  trot::Rng rng = trot::Rng::stream(o.seed, 0x6b69636b);  // "kick"
  std::vector<Row> rows;
  for (const auto& m : bench.world().motions().motions())
    if (m.category == MotionCategory::Shot && (o.only.empty() || o.only == m.name))
      rows.push_back(runShot(bench, m, o, rng));
  if (rows.empty()) throw std::runtime_error("no shot named '" + o.only + "'");
  std::cout << "| shot | area | nominal deg | mean deg | spread deg | distance mm | ball touched | within 20 deg |\n"
            << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  int below80 = 0;
  int below992 = 0;
  double lowest = 1.0;
  std::string lowestName;
  for (const Row& r : rows) {
    std::cout << std::fixed << std::setprecision(1) << "| " << r.name << " | " << r.area << " | " << r.nominalDeg
              << " | " << r.meanDeg << " | " << r.spreadDeg << " | " << std::setprecision(0) << r.distanceMm << " | "
              << std::setprecision(1) << 100.0 * r.touchRate << " % | " << 100.0 * r.hitRate << " % |\n";
    if (r.hitRate < 0.8) ++below80;
    if (r.hitRate < 0.992) ++below992;
    if (r.hitRate < lowest) {
      lowest = r.hitRate;
      lowestName = r.name;
    }
  }
  std::cout << rows.size() << " shots x " << o.trials << " tries, seed " << o.seed << "; below 80 %: " << below80
            << "; below 99.2 %: " << below992 << "; lowest " << std::setprecision(1) << 100.0 * lowest << " % ("
            << lowestName << ")\n";
  if (!o.csv.empty()) {
    std::ofstream csv(o.csv);
    if (!csv) throw std::runtime_error(o.csv + ": cannot write");
    csv << "shot,area,nominal_deg,mean_deg,spread_deg,distance_mm,touch_rate,hit_rate\n";
    for (const Row& r : rows)
      csv << r.name << "," << r.area << "," << r.nominalDeg << "," << r.meanDeg << "," << r.spreadDeg << ","
          << r.distanceMm << "," << r.touchRate << "," << r.hitRate << "\n";
  }
  trot::tools::exitCode() = below80 == 0 ? 0 : 1;
}

void setup(CLI::App& root) {
  auto o = std::make_shared<Options>();
  auto& group = trot::tools::subcommandGroup(root, "experiment", "experiments that produce the READMEs' figures");
  auto* cmd = group.add_subcommand(
      "kicks", "every shot many times with noise, played by the motion engine in the simulator's world");
  cmd->add_option("--trials", o->trials, "tries per shot")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", o->seed, "random seed");
  cmd->add_option("--csv", o->csv, "also write the table as CSV");
  cmd->add_option("--approach-sigma", o->approachSigmaMm, "mm, Gaussian error of the ball's place beyond its area");
  cmd->add_option("--speed-sigma", o->speedSigma, "relative Gaussian error of the kick speed (world)");
  cmd->add_option("--direction-sigma", o->directionSigmaDeg, "deg, Gaussian error of the kick direction (world)");
  cmd->add_option("--slip", o->slip, "fraction of stance-foot motion lost to slip (world)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--gait-noise", o->gaitNoise, "relative s.d. of each step's body displacement (world)");
  cmd->add_option("--dir", o->motionDir, "folder of *.motion files (default: data/motions)");
  cmd->add_option("--shot", o->only, "run only this shot");
  cmd->add_flag("--misses", o->misses, "print every try that misses (ball place, touched, error, body motion)");
  cmd->callback(trot::tools::reportingErrors("trot experiment kicks", [o] { run(*o); }));
}
}  // namespace

TROT_COMMAND("experiment-kicks", setup);
