// trot experiment localization: one robot running the whole firmware (vision, world model,
// behaviour, motion) over a simulated world it shares with the ball. It walks a scripted tour
// (waypoints and turns on the spot, head scanning), is teleported ("kidnapped") a few times, and
// every cognition cycle the firmware's RobotPose and BallModel are compared with the world's
// truth. Writes localization.csv, localization.png and figures.txt and prints the figures.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "command_registry.hpp"
#include "trot/behaviors/lua_behavior.hpp"
#include "trot/firmware/config_schema.hpp"
#include "trot/firmware/runtime.hpp"
#include "trot/representations/motion.hpp"
#include "trot/representations/percepts.hpp"
#include "trot/representations/world.hpp"
#include "trot/sim/sim_backend.hpp"

namespace {
using namespace trot;

constexpr double kPi = std::numbers::pi;

// The tour, as a Lua behaviour over the shipped core: walk to waypoints on the robot's own
// estimate (as any behaviour would), turn on the spot between them, and scan with the head.
constexpr const char* kTourLua = R"lua(-- Written by `trot experiment localization`: the scripted tour of the robot.
local points = { { 1400, 700 }, { 1400, -700 }, { 0, -900 }, { -1400, -700 }, { -1400, 700 }, { 0, 900 }, { 0, 0 } }
Tour = Behavior("Tour")
function Tour.init()
  memory.leg = memory.leg or 1
  Tour.setState("walk")
end
function Tour.walk()
  local p = points[memory.leg]
  local d = trot.walkTo(p[1], p[2], 0)
  trot.headScan(0)
  if d < 250 or Tour.timeInState() > 20 then
    memory.leg = memory.leg % #points + 1
    Tour.setState("turn")
  end
end
function Tour.turn()
  trot.walk(0, 0, 0.8)
  trot.headScan(0)
  if Tour.timeInState() > 3 then Tour.setState("walk") end
end
function tour(w) return Tour end
)lua";

struct Options {
  std::uint64_t seed = 1;
  double seconds = 90.0;
  int kidnaps = 3;
  double warmupS = 8.0;          // excluded from the steady-state error: the prior is uniform
  double recoveryWindowS = 8.0;  // after a kidnap, excluded from the steady-state error
  double ballEveryS = 6.0;       // the ball is placed anew in front of the robot this often
  std::string out = "results/localization";
  std::vector<std::string> overrides;
};

struct Sample {
  double t = 0.0;
  double tx = 0, ty = 0, tth = 0;  // truth
  double ex = 0, ey = 0, eth = 0;  // firmware estimate
  double posErr = 0, headErr = 0;  // mm, rad (absolute)
  double confidence = 0;
  int phase = 0;  // 0 steady, 1 warm-up, 2 recovering from a kidnap
  bool ballSeen = false;
  bool ballCounted = false;                 // seen, within 2 m, not just placed
  double ballDist = 0;                      // true distance robot-ball (mm)
  double ballRelErr = 0;                    // BallModel.position vs true ball in the true robot frame
  double ballFieldErr = 0;                  // BallModel.fieldPosition vs true ball
  double bx = 0, by = 0, bex = 0, bey = 0;  // true / estimated robot-frame ball
  double ox = 0, oy = 0, oth = 0;           // odometry (MotionInfo)
};

struct Kidnap {
  double t = 0.0;
  double fromX = 0, fromY = 0, toX = 0, toY = 0, toTheta = 0;
  double recoveryS = -1.0;  // first time the error is under 200 mm and stays so for 1 s
  double errorAt5s = -1.0;
};

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

double segmentDistance(double px, double py, const LineSegment& l) {
  const double dx = l.to.x - l.from.x, dy = l.to.y - l.from.y;
  const double len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((px - l.from.x) * dx + (py - l.from.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(px - (l.from.x + t * dx), py - (l.from.y + t * dy));
}

// How good vision's percepts are, judged from the true pose: what the localiser has to work with.
struct PerceptStats {
  std::vector<double> beaconBearing, beaconDistanceRel, goalBearing, postBearing, lineDistance;
  std::array<std::vector<double>, 5> lineByRange;  // 0-0.5, 0.5-1, 1-1.5, 1.5-2, > 2 m
  int frames = 0, framesWithLandmark = 0;
  void add(const FieldModel& field, const std::vector<LineSegment>& lines, double x, double y, double theta,
           const LandmarkPercepts& lm, const LinePointPercepts& lp) {
    ++frames;
    framesWithLandmark += lm.landmarks.empty() ? 0 : 1;
    for (const Landmark& l : lm.landmarks) {
      Vec2 target;
      if (l.type == LandmarkType::Beacon) {
        if (l.id >= field.beacons.size()) continue;
        target = field.beacons[l.id].position;
      } else {
        if (l.id >= field.goals.size()) continue;
        const GoalModel& g = field.goals[l.id];
        target = l.type == LandmarkType::GoalCenter
                     ? g.center()
                     : (l.type == LandmarkType::GoalPostLeft ? g.leftPost() : g.rightPost());
      }
      const double bearing = std::fabs(wrap(std::atan2(target.y - y, target.x - x) - theta - l.bearing)) * 180.0 / kPi;
      if (l.type == LandmarkType::Beacon) {
        beaconBearing.push_back(bearing);
        const double d = std::hypot(target.x - x, target.y - y);
        if (l.distanceMm > 0.0F) beaconDistanceRel.push_back((l.distanceMm - d) / d);  // signed
      } else if (l.type == LandmarkType::GoalCenter) {
        goalBearing.push_back(bearing);
      } else {
        postBearing.push_back(bearing);
      }
    }
    const double c = std::cos(theta), sn = std::sin(theta);
    for (const Vec2& p : lp.points) {
      const double fx = x + c * p.x - sn * p.y, fy = y + sn * p.x + c * p.y;
      double best = std::fabs(std::hypot(fx, fy) - field.centerCircleDiameter / 2.0);
      for (const auto& l : lines) best = std::min(best, segmentDistance(fx, fy, l));
      lineDistance.push_back(best);
      lineByRange[static_cast<std::size_t>(std::min(4.0, std::floor(std::hypot(p.x, p.y) / 500.0)))].push_back(best);
    }
  }
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double k = p * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(k);
  const double f = k - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1.0 - f) + v[i + 1] * f : v[i];
}
double mean(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

void writeTour(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "tour.lua") << kTourLua;
  const std::filesystem::path core = dir / "core";
  std::error_code ec;
  std::filesystem::remove_all(core, ec);
  std::filesystem::create_directory_symlink(
      std::filesystem::absolute(std::filesystem::path(behaviors::defaultBehaviorsDir()) / "core"), core);
}

// Field view (truth black, estimate red, kidnaps blue) above the error against time.
void writePlot(const std::string& path, const FieldModel& field, const std::vector<Sample>& samples,
               const std::vector<Kidnap>& kidnaps, double seconds) {
  const int width = 1100;
  const double scale = 1000.0 / (field.length + 2.0 * field.fringeEnd);
  const int fieldH = static_cast<int>((field.width + 2.0 * field.fringeSide) * scale) + 20;
  const int plotH = 260;
  cv::Mat image(fieldH + 2 * plotH + 40, width, CV_8UC3, cv::Scalar(255, 255, 255));
  auto fp = [&](double x, double y) {
    return cv::Point(50 + static_cast<int>((x + field.halfLength() + field.fringeEnd) * scale),
                     10 + static_cast<int>((field.halfWidth() + field.fringeSide - y) * scale));
  };
  cv::rectangle(image, fp(-field.halfLength() - field.fringeEnd, field.halfWidth() + field.fringeSide),
                fp(field.halfLength() + field.fringeEnd, -field.halfWidth() - field.fringeSide), {120, 200, 120},
                cv::FILLED);
  for (const auto& l : field.lines()) cv::line(image, fp(l.from.x, l.from.y), fp(l.to.x, l.to.y), {255, 255, 255}, 2);
  cv::circle(image, fp(0, 0), static_cast<int>(field.centerCircleDiameter / 2.0 * scale), {255, 255, 255}, 2);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const auto& a = samples[i - 1];
    const auto& b = samples[i];
    if (b.t - a.t > 0.2) continue;
    const bool jump = std::hypot(b.tx - a.tx, b.ty - a.ty) > 300.0;
    if (!jump) cv::line(image, fp(a.tx, a.ty), fp(b.tx, b.ty), {0, 0, 0}, 2);
    if (std::hypot(b.ex - a.ex, b.ey - a.ey) < 300.0) cv::line(image, fp(a.ex, a.ey), fp(b.ex, b.ey), {40, 40, 220}, 1);
  }
  for (const auto& k : kidnaps) {
    cv::arrowedLine(image, fp(k.fromX, k.fromY), fp(k.toX, k.toY), {200, 80, 0}, 2, cv::LINE_8, 0, 0.05);
  }
  cv::putText(image, "truth (black), firmware RobotPose (red), kidnaps (blue arrows)", {50, fieldH + 5},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0});

  auto panel = [&](int top, const char* title, double maxValue, double line1, double line2, auto value) {
    const cv::Rect plot(70, top + 25, width - 100, plotH - 55);
    cv::rectangle(image, plot, {0, 0, 0}, 1);
    auto px = [&](double t) { return plot.x + static_cast<int>(t / seconds * plot.width); };
    auto py = [&](double v) {
      return plot.y + plot.height - static_cast<int>(std::min(v, maxValue) / maxValue * plot.height);
    };
    cv::putText(image, title, {plot.x, top + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0});
    for (int k = 0; k <= 4; ++k) {
      const double v = maxValue * k / 4.0;
      std::ostringstream s;
      s << v;
      cv::putText(image, s.str(), {plot.x - 55, py(v) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0});
    }
    for (int t = 0; t <= static_cast<int>(seconds); t += 10) {
      cv::line(image, {px(t), plot.y + plot.height}, {px(t), plot.y + plot.height + 5}, {0, 0, 0});
      cv::putText(image, std::to_string(t) + " s", {px(t) - 10, plot.y + plot.height + 20}, cv::FONT_HERSHEY_SIMPLEX,
                  0.4, {0, 0, 0});
    }
    for (const double l : {line1, line2})
      for (int x = plot.x; x < plot.x + plot.width; x += 12)
        cv::line(image, {x, py(l)}, {std::min(x + 6, plot.x + plot.width), py(l)}, {0, 0, 0});
    for (const auto& k : kidnaps) cv::line(image, {px(k.t), plot.y}, {px(k.t), plot.y + plot.height}, {200, 80, 0}, 1);
    for (std::size_t i = 1; i < samples.size(); ++i) {
      const double a = value(samples[i - 1]);
      const double b = value(samples[i]);
      if (std::isnan(a) || std::isnan(b)) continue;
      cv::line(image, {px(samples[i - 1].t), py(a)}, {px(samples[i].t), py(b)}, {40, 40, 220}, 1);
    }
  };
  panel(fieldH + 20, "position error (mm); dashed 100 and 200 mm; blue: kidnaps", 1000.0, 100.0, 200.0,
        [](const Sample& s) { return s.posErr; });
  panel(fieldH + 20 + plotH, "heading error (deg, dashed 5) and ball error while seen within 2 m (dots, mm / 10)", 50.0,
        5.0, 10.0, [](const Sample& s) { return s.headErr * 180.0 / kPi; });
  // Ball errors as dots in the second panel (mm / 10 on the same axis).
  {
    const cv::Rect plot(70, fieldH + 20 + plotH + 25, width - 100, plotH - 55);
    for (const auto& s : samples) {
      if (!s.ballCounted) continue;
      const int x = plot.x + static_cast<int>(s.t / seconds * plot.width);
      const int y = plot.y + plot.height - static_cast<int>(std::min(s.ballRelErr / 10.0, 50.0) / 50.0 * plot.height);
      cv::circle(image, {x, y}, 1, {0, 140, 255}, cv::FILLED);
    }
  }
  if (!cv::imwrite(path, image)) throw std::runtime_error(path + ": cannot write");
}

int run(const Options& o) {
  const FieldModel field = loadField(defaultFieldPath());
  const ConfigSchema schema = firmware::makeConfigSchema();
  Config config(schema);
  const std::filesystem::path out(o.out);
  std::filesystem::create_directories(out);
  const std::filesystem::path tourDir = out / "tour";
  writeTour(tourDir);
  config.applyOverride("log.level=warn");
  spdlog::set_level(spdlog::level::warn);
  config.applyOverride("log.image_every=0");
  config.applyOverride("behavior.lua.dir=" + std::filesystem::absolute(tourDir).string());
  config.applyOverride("behavior.lua.entry=tour.lua");
  config.applyOverride("behavior.lua.root=tour");
  config.applyOverride("behavior.lua.hot_reload=false");
  for (const auto& s : o.overrides) config.applyOverride(s);

  Rng rng = Rng::stream(o.seed, 0x10CA1);
  sim::World world(field, sim::WorldOptions{}, o.seed);
  const int index = world.addRobot(sim::Uniform::Red, 1, -1200.0, -600.0, 0.4);
  world.placeBall(-400.0, -300.0);
  hal::BackendOptions b;
  b.lockstep = true;
  b.seed = Rng::stream(o.seed, 1000).next();
  b.team = 1;
  b.player = 1;
  b.motionPeriod = config.getInt("motion.period_ms") * hal::kNsPerMs;
  b.cameraPeriod = config.getInt("cognition.period_ms") * hal::kNsPerMs;
  sim::SimBackend backend(b, world, index, nullptr);
  firmware::RuntimeOptions ro;
  ro.seed = b.seed;
  ro.team = b.team;
  ro.player = b.player;
  ro.configDump = config.dump();
  firmware::Runtime runtime(config, backend, ro);

  const double dt = static_cast<double>(config.getInt("motion.period_ms")) / 1000.0;
  std::vector<double> kidnapTimes;
  for (int k = 0; k < o.kidnaps; ++k)
    kidnapTimes.push_back(o.warmupS +
                          (o.seconds - o.warmupS) * (static_cast<double>(k) + 0.4) / static_cast<double>(o.kidnaps));
  std::vector<Kidnap> kidnaps;
  std::vector<Sample> samples;
  PerceptStats percepts;
  const std::vector<LineSegment> fieldLines = field.lines();
  samples.reserve(static_cast<std::size_t>(o.seconds * 30.0) + 16);
  double lastBallPlaced = 0.0;
  double nextBall = o.ballEveryS;
  std::size_t nextKidnap = 0;
  double t = 0.0;
  while (t < o.seconds) {
    backend.advance();
    runtime.motionCycle();
    if (runtime.cognitionCycle()) {
      const auto& bb = runtime.cognition().blackboard();
      const RobotPose& pose = bb.get<RobotPose>();
      const BallModel& ball = bb.get<BallModel>();
      const sim::SimRobot& r = world.robot(index);
      percepts.add(field, fieldLines, r.x, r.y, r.theta, bb.get<LandmarkPercepts>(), bb.get<LinePointPercepts>());
      if (std::getenv("TROT_LOC_DEBUG") != nullptr) {
        std::cerr << "t=" << t << " true " << r.x << "," << r.y << "," << r.theta << " est " << pose.pose.x << ","
                  << pose.pose.y << "," << pose.pose.theta << " conf " << pose.confidence << " lines "
                  << bb.get<LinePointPercepts>().points.size() << " |";
        for (const Landmark& l : bb.get<LandmarkPercepts>().landmarks)
          std::cerr << " " << static_cast<int>(l.type) << "/" << static_cast<int>(l.id) << " b=" << l.bearing
                    << " d=" << l.distanceMm;
        std::cerr << "\n";
      }
      Sample s;
      s.t = t;
      s.tx = r.x;
      s.ty = r.y;
      s.tth = r.theta;
      const Pose2& odo = bb.get<MotionInfo>().odometry;
      s.ox = odo.x;
      s.oy = odo.y;
      s.oth = odo.theta;
      s.ex = pose.pose.x;
      s.ey = pose.pose.y;
      s.eth = pose.pose.theta;
      s.posErr = std::hypot(s.ex - s.tx, s.ey - s.ty);
      s.headErr = std::fabs(wrap(s.eth - s.tth));
      s.confidence = pose.confidence;
      const bool recovering = !kidnaps.empty() && t - kidnaps.back().t < o.recoveryWindowS;
      s.phase = t < o.warmupS ? 1 : (recovering ? 2 : 0);
      const double dx = world.ballX() - r.x;
      const double dy = world.ballY() - r.y;
      const double c = std::cos(r.theta), sn = std::sin(r.theta);
      s.bx = c * dx + sn * dy;
      s.by = -sn * dx + c * dy;
      s.bex = ball.position.x;
      s.bey = ball.position.y;
      s.ballDist = std::hypot(dx, dy);
      s.ballSeen = ball.seenThisFrame;
      s.ballRelErr = std::hypot(s.bex - s.bx, s.bey - s.by);
      s.ballFieldErr = std::hypot(ball.fieldPosition.x - world.ballX(), ball.fieldPosition.y - world.ballY());
      s.ballCounted = s.ballSeen && s.ballDist <= 2000.0 && t - lastBallPlaced > 1.0;
      samples.push_back(s);
      // Kidnap recovery bookkeeping.
      for (auto& k : kidnaps) {
        if (k.errorAt5s < 0.0 && t - k.t >= 5.0) k.errorAt5s = s.posErr;
      }
    }
    // Teleports happen between cycles, as a referee's hand would.
    if (nextKidnap < kidnapTimes.size() && t >= kidnapTimes[nextKidnap]) {
      const sim::SimRobot& r = world.robot(index);
      Kidnap k;
      k.t = t;
      k.fromX = r.x;
      k.fromY = r.y;
      do {
        k.toX = rng.uniform(-field.halfLength() + 600.0, field.halfLength() - 600.0);
        k.toY = rng.uniform(-field.halfWidth() + 500.0, field.halfWidth() - 500.0);
      } while (std::hypot(k.toX - k.fromX, k.toY - k.fromY) < 1500.0);
      k.toTheta = rng.uniform(-kPi, kPi);
      world.placeRobot(index, k.toX, k.toY, k.toTheta);
      kidnaps.push_back(k);
      ++nextKidnap;
    }
    if (t >= nextBall) {
      // The ball anew, 0.5 to 1.8 m in front of the robot, on the field.
      const sim::SimRobot& r = world.robot(index);
      const double d = rng.uniform(500.0, 1800.0);
      const double a = r.theta + rng.uniform(-0.8, 0.8);
      const double x = std::clamp(r.x + d * std::cos(a), -field.halfLength() + 200.0, field.halfLength() - 200.0);
      const double y = std::clamp(r.y + d * std::sin(a), -field.halfWidth() + 200.0, field.halfWidth() - 200.0);
      world.placeBall(x, y);
      lastBallPlaced = t;
      nextBall += o.ballEveryS;
    }
    world.step(dt);
    t += dt;
  }

  // Recovery: the first cycle after which the error stays under 200 mm for a second.
  for (auto& k : kidnaps) {
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (samples[i].t < k.t || samples[i].posErr >= 200.0) continue;
      bool stays = true;
      for (std::size_t j = i; j < samples.size() && samples[j].t < samples[i].t + 1.0; ++j)
        stays = stays && samples[j].posErr < 200.0;
      if (stays) {
        k.recoveryS = samples[i].t - k.t;
        break;
      }
    }
  }
  double convergenceS = -1.0;
  for (std::size_t i = 0; i < samples.size() && convergenceS < 0.0; ++i) {
    if (samples[i].posErr >= 200.0) continue;
    bool stays = true;
    for (std::size_t j = i; j < samples.size() && samples[j].t < samples[i].t + 1.0; ++j)
      stays = stays && samples[j].posErr < 200.0;
    if (stays) convergenceS = samples[i].t;
  }

  // Odometry against the truth over 1 s windows (no kidnap inside): translation and rotation
  // error of the odometry's relative motion, per metre / per radian of true motion.
  std::vector<double> odoTrans, odoRot;
  double trueDist = 0.0, trueTurn = 0.0;
  for (std::size_t i = 0, j = 0; i < samples.size(); ++i) {
    while (j < samples.size() && samples[j].t < samples[i].t + 1.0) ++j;
    if (j >= samples.size()) break;
    const auto& a = samples[i];
    const auto& e = samples[j];
    bool jump = false;
    for (const auto& k : kidnaps) jump = jump || (k.t >= a.t && k.t <= e.t);
    if (jump || i % 25 != 0) continue;
    auto rel = [](double x0, double y0, double t0, double x1, double y1, double t1, double& rx, double& ry,
                  double& rt) {
      const double c = std::cos(t0), sn = std::sin(t0);
      rx = c * (x1 - x0) + sn * (y1 - y0);
      ry = -sn * (x1 - x0) + c * (y1 - y0);
      rt = wrap(t1 - t0);
    };
    double tx, ty, tt, ox, oy, ot;
    rel(a.tx, a.ty, a.tth, e.tx, e.ty, e.tth, tx, ty, tt);
    rel(a.ox, a.oy, a.oth, e.ox, e.oy, e.oth, ox, oy, ot);
    odoTrans.push_back(std::hypot(ox - tx, oy - ty));
    if (std::getenv("TROT_LOC_DEBUG") != nullptr)
      std::cerr << "odo t=" << a.t << " true " << tx << "," << ty << "," << tt << " odo " << ox << "," << oy << ","
                << ot << "\n";
    odoRot.push_back(std::fabs(wrap(ot - tt)) * 180.0 / kPi);
    trueDist += std::hypot(tx, ty);
    trueTurn += std::fabs(tt);
  }
  std::vector<double> pos, head, ballRel, ballField;
  int ballSeen = 0;
  for (const auto& s : samples) {
    if (s.phase == 0) {
      pos.push_back(s.posErr);
      head.push_back(s.headErr * 180.0 / kPi);
    }
    ballSeen += s.ballSeen ? 1 : 0;
    if (s.ballCounted) {
      ballRel.push_back(s.ballRelErr);
      if (s.phase == 0) ballField.push_back(s.ballFieldErr);
    }
  }

  {
    std::ofstream csv(out / "localization.csv");
    csv << "t_s,true_x,true_y,true_theta,est_x,est_y,est_theta,pos_err_mm,heading_err_deg,confidence,phase,ball_seen,"
           "ball_counted,"
           "ball_dist_mm,ball_true_rel_x,ball_true_rel_y,ball_est_rel_x,ball_est_rel_y,ball_rel_err_mm,ball_field_err_"
           "mm\n";
    csv << std::fixed << std::setprecision(3);
    for (const auto& s : samples)
      csv << s.t << ',' << s.tx << ',' << s.ty << ',' << s.tth << ',' << s.ex << ',' << s.ey << ',' << s.eth << ','
          << s.posErr << ',' << s.headErr * 180.0 / kPi << ',' << s.confidence << ','
          << (s.phase == 0 ? "steady" : (s.phase == 1 ? "warmup" : "recovery")) << ',' << (s.ballSeen ? 1 : 0) << ','
          << (s.ballCounted ? 1 : 0) << ',' << s.ballDist << ',' << s.bx << ',' << s.by << ',' << s.bex << ',' << s.bey
          << ',' << s.ballRelErr << ',' << s.ballFieldErr << '\n';
  }
  writePlot((out / "localization.png").string(), field, samples, kidnaps, o.seconds);

  std::ostringstream fig;
  fig << std::fixed << std::setprecision(1);
  fig << "cycles " << samples.size() << "\n";
  fig << "convergence_s " << convergenceS << "\n";
  fig << "steady_cycles " << pos.size() << "\n";
  fig << "pos_err_mean_mm " << mean(pos) << "\n";
  fig << "pos_err_median_mm " << percentile(pos, 0.5) << "\n";
  fig << "pos_err_p95_mm " << percentile(pos, 0.95) << "\n";
  fig << "heading_err_mean_deg " << mean(head) << "\n";
  fig << "heading_err_median_deg " << percentile(head, 0.5) << "\n";
  double worstRecovery = kidnaps.empty() ? 0.0 : -1.0;
  bool allRecovered = true;
  for (std::size_t i = 0; i < kidnaps.size(); ++i) {
    const auto& k = kidnaps[i];
    fig << "kidnap" << i + 1 << "_t_s " << k.t << "\n";
    fig << "kidnap" << i + 1 << "_jump_mm " << std::hypot(k.toX - k.fromX, k.toY - k.fromY) << "\n";
    fig << "kidnap" << i + 1 << "_recovery_s " << k.recoveryS << "\n";
    fig << "kidnap" << i + 1 << "_err_at_5s_mm " << k.errorAt5s << "\n";
    if (k.recoveryS < 0.0) allRecovered = false;
    worstRecovery = std::max(worstRecovery, k.recoveryS);
  }
  fig << "kidnap_worst_recovery_s " << (allRecovered ? worstRecovery : -1.0) << "\n";
  fig << "ball_seen_cycles " << ballSeen << "\n";
  fig << "ball_counted_cycles " << ballRel.size() << "\n";
  fig << "ball_rel_err_median_mm " << percentile(ballRel, 0.5) << "\n";
  fig << "ball_rel_err_p90_mm " << percentile(ballRel, 0.9) << "\n";
  fig << "ball_field_err_median_mm " << percentile(ballField, 0.5) << "\n";
  fig << "percept_frames_with_landmark_pct " << 100.0 * percepts.framesWithLandmark / std::max(1, percepts.frames)
      << "\n";
  fig << "percept_beacons " << percepts.beaconBearing.size() << "\n";
  fig << "percept_beacon_bearing_err_median_deg " << percentile(percepts.beaconBearing, 0.5) << "\n";
  fig << "percept_beacon_bearing_err_p90_deg " << percentile(percepts.beaconBearing, 0.9) << "\n";
  std::vector<double> beaconDistanceAbs = percepts.beaconDistanceRel;
  for (double& e : beaconDistanceAbs) e = std::fabs(e);
  fig << "percept_beacon_distance_err_median_pct " << 100.0 * percentile(beaconDistanceAbs, 0.5) << "\n";
  fig << "percept_beacon_distance_bias_median_pct " << 100.0 * percentile(percepts.beaconDistanceRel, 0.5) << "\n";
  fig << "percept_goals " << percepts.goalBearing.size() << "\n";
  fig << "percept_goal_bearing_err_median_deg " << percentile(percepts.goalBearing, 0.5) << "\n";
  fig << "percept_goal_bearing_err_p90_deg " << percentile(percepts.goalBearing, 0.9) << "\n";
  fig << "percept_posts " << percepts.postBearing.size() << "\n";
  fig << "percept_post_bearing_err_median_deg " << percentile(percepts.postBearing, 0.5) << "\n";
  fig << "percept_post_bearing_err_p90_deg " << percentile(percepts.postBearing, 0.9) << "\n";
  fig << "percept_line_points " << percepts.lineDistance.size() << "\n";
  fig << "percept_line_point_err_median_mm " << percentile(percepts.lineDistance, 0.5) << "\n";
  fig << "percept_line_point_err_p90_mm " << percentile(percepts.lineDistance, 0.9) << "\n";
  for (std::size_t k = 0; k < percepts.lineByRange.size(); ++k) {
    const char* names[] = {"0_500", "500_1000", "1000_1500", "1500_2000", "2000_up"};
    fig << "percept_line_points_" << names[k] << "mm " << percepts.lineByRange[k].size() << " median_err_mm "
        << percentile(percepts.lineByRange[k], 0.5) << " p90_err_mm " << percentile(percepts.lineByRange[k], 0.9)
        << "\n";
  }
  fig << "odometry_windows_1s " << odoTrans.size() << "\n";
  fig << "odometry_true_speed_mm_s " << trueDist / std::max<double>(1.0, static_cast<double>(odoTrans.size())) << "\n";
  fig << "odometry_true_turn_deg_s "
      << trueTurn * 180.0 / kPi / std::max<double>(1.0, static_cast<double>(odoTrans.size())) << "\n";
  fig << "odometry_trans_err_per_s_median_mm " << percentile(odoTrans, 0.5) << "\n";
  fig << "odometry_rot_err_per_s_median_deg " << percentile(odoRot, 0.5) << "\n";
  const nlohmann::json stats = runtime.statsJson();
  if (stats.contains("self_locator")) {
    const auto& sl = stats["self_locator"];
    fig << "self_locator_reset_particles_per_cycle "
        << sl.value("reset_particles", 0.0) / std::max<double>(1.0, static_cast<double>(samples.size())) << "\n";
    fig << "self_locator_rejected_observations " << sl.value("rejected_observations", 0.0) << "\n";
    fig << std::setprecision(3) << "self_locator_mean_fit " << sl.value("mean_fit", 0.0) << "\n"
        << std::setprecision(1);
  }
  std::ofstream(out / "figures.txt") << fig.str();
  std::cout << fig.str() << "wrote " << (out / "localization.csv").string() << ", "
            << (out / "localization.png").string() << " and " << (out / "figures.txt").string() << "\n";
  return 0;
}

void setup(CLI::App& root) {
  CLI::App& group = trot::tools::subcommandGroup(root, "experiment", "reproduce the papers' experiments");
  auto* cmd = group.add_subcommand(
      "localization",
      "one robot with the whole firmware in the simulator: self-localisation and ball error against the truth, "
      "kidnap recovery");
  auto o = std::make_shared<Options>();
  cmd->add_option("--seed", o->seed, "seed of the run");
  cmd->add_option("--seconds", o->seconds, "simulated time")->check(CLI::Range(5.0, 3600.0));
  cmd->add_option("--kidnaps", o->kidnaps, "teleports of the robot, spread over the run")->check(CLI::Range(0, 100));
  cmd->add_option("--warmup", o->warmupS, "seconds left out of the steady-state error at the start (uniform prior)");
  cmd->add_option("--recovery-window", o->recoveryWindowS, "seconds after a kidnap left out of the steady-state error");
  cmd->add_option("--ball-every", o->ballEveryS, "seconds between placements of the ball in front of the robot")
      ->check(CLI::Range(1.0, 3600.0));
  cmd->add_option("--out", o->out, "output folder (localization.csv, localization.png, figures.txt)");
  cmd->add_option("--set", o->overrides, "firmware config override key=value (repeatable)");
  cmd->callback(
      trot::tools::reportingErrors("trot experiment localization", [o] { trot::tools::exitCode() = run(*o); }));
}
}  // namespace

TROT_COMMAND("experiment-localization", setup);
