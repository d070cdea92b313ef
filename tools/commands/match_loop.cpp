#include "match_loop.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>

#include "match_external.hpp"
#include "trot/representations/behavior.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/motion.hpp"
#include "trot/representations/percepts.hpp"
#include "trot/representations/world.hpp"

namespace trot::tools {
namespace {
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

std::vector<RobotStepper::Robot> inProcessRobots(const std::vector<Player>& players) {
  std::vector<RobotStepper::Robot> robots;
  for (const auto& p : players)
    if (p.runtime) robots.push_back({p.backend.get(), p.runtime.get()});
  return robots;
}

std::vector<sim::SimBackend*> backendsOf(const std::vector<Player>& players) {
  std::vector<sim::SimBackend*> backends;
  for (const auto& p : players) backends.push_back(p.backend.get());
  return backends;
}

// Goals add ready and set phases to the expected time: stop only far past it, so that a match
// never runs away.
double maxTimeOf(const MatchOptions& o, const sim::RefereeOptions& r) {
  const double expected = o.minutes * 60.0 + 2 * (r.initialSeconds + r.readySeconds + r.setSeconds);
  return expected * 4.0 + 60.0;
}

}  // namespace

// The per-robot phase of each step runs on a pool of --threads threads; the steps that render
// and run cognition are every cognition.period_ms / motion.period_ms-th.
MatchLoop::MatchLoop(Match& match, const Config& config, const std::vector<FailureSpec>& failures,
                     const MatchOptions& o)
    : match_(match),
      o_(o),
      failures_(failures),
      dt_(static_cast<double>(config.getInt("motion.period_ms")) / 1000.0),
      stepper_(inProcessRobots(match.players), o.threads),
      localization_(match.world.robotCount(), o.minutes * 600.0 + 600.0),
      receptions_(match.world.robotCount()),
      localizationSeries_((std::filesystem::path(o.out) / "localization.csv").string()),
      stepsPerFrame_(static_cast<std::uint64_t>(
          std::max<std::int64_t>(1, config.getInt("cognition.period_ms") / config.getInt("motion.period_ms")))),
      maxTime_(maxTimeOf(o, match.refereeOptions)),
      backends_(backendsOf(match.players)),
      recorder_(match.world, match.referee, sim::WorldOptions{}.ballDamping) {
  track_.init(match.field);
  if (config.getBool("behavior.trap.in_play")) {
    trapAttempts_.emplace(match.world.robotCount());
    arrivals_.assign(static_cast<std::size_t>(match.world.robotCount()), 0);
  }
}

void MatchLoop::run() {
  wallStart_ = Clock::now();
  while (!stopped_ && !match_.referee.finished() && simTime_ < maxTime_) {
    injectFailures();
    stepRobots();
    collectDepartures();
    stepWorld();
    recorder_.step(match_.world, match_.referee, dt_);
    simTime_ += dt_;
    ++step_;
    record();
    if (observer_ == nullptr || !observer_->stepped(simTime_, step_)) pace();
  }
  wallS_ = seconds(wallStart_, Clock::now());
  metrics_ = recorder_.finish(match_.referee);
  if (trapAttempts_) trapAttempts_->close(simTime_);
  showProgress(1.0);
  if (isatty(STDERR_FILENO) != 0) std::cerr << "\n";
}

void MatchLoop::injectFailures() {
  if (failures_.empty()) return;
  const auto active = applyFailures(failures_, simTime_, backends_);
  match_.network.setTeamLoss(active.teamLoss >= 0.0 ? active.teamLoss : o_.teamLoss);
  gameControllerSilent_ = active.gameControllerSilent;
}

// The firmware processes get their frames first, so they work while the in-process robots run.
void MatchLoop::stepRobots() {
  if (o_.external > 0) {
    for (auto& p : match_.players)
      if (!p.runtime && p.removedReason.empty()) p.backend->advance();  // nobody renders for a robot that left
    match_.bridge.sendStep();
  }
  stepper_.step((step_ + 1) % stepsPerFrame_ == 0);
}

void MatchLoop::collectDepartures() {
  if (o_.external == 0) return;
  const auto t0 = Clock::now();
  match_.bridge.collectReplies(departures_);
  removeDeparted(match_, departures_, simTime_);
  stages_.bridgeS += seconds(t0, Clock::now());
}

void MatchLoop::stepWorld() {
  const auto t0 = Clock::now();
  match_.network.pump(simTime_);
  match_.world.step(dt_);
  const auto t1 = Clock::now();
  stages_.physicsS += seconds(t0, t1);
  sim::Referee& referee = match_.referee;
  if (referee.step(dt_) && !gameControllerSilent_)
    match_.network.broadcastGameController(referee.packet().data(), referee.packet().size());
  whistleReaction_.observe(match_.world, referee);
  stages_.refereeS += seconds(t1, Clock::now());
}

// The heat map and the receptions every step of play; the localisation and the track every 100 ms.
void MatchLoop::record() {
  const sim::World& world = match_.world;
  if (match_.referee.inPlay()) track_.addHeat(match_.field, world.ballX(), world.ballY());
  receptions_.add(world, match_.referee.inPlay(), simTime_);
  if (trapAttempts_) recordTrapAttempts();
  if (step_ % 20 == 0) {
    recordLocalization();
    recordTrack();
  }
  if (step_ % 200 == 0) showProgress(std::min(1.0, match_.referee.matchTime() / (o_.minutes * 60.0)));
}

namespace {

evaluation::ReceiveState receiveStateOf(const BehaviorReport& report) {
  using evaluation::ReceiveState;
  const std::string_view path(report.path.data(), strnlen(report.path.data(), report.path.size()));
  if (path.find("receive") == std::string_view::npos) return ReceiveState::Off;
  const std::string_view state(report.state.data(), strnlen(report.state.data(), report.state.size()));
  if (state == "face") return ReceiveState::Face;
  if (state == "trap") return ReceiveState::Trap;
  if (state == "judge") return ReceiveState::Judge;
  return ReceiveState::Finish;
}

}  // namespace

// What the receive skill saw each cognition frame (the steps that ran cognition), and the
// world's truth every step.
void MatchLoop::recordTrapAttempts() {
  const sim::World& world = match_.world;
  const bool frame = step_ % stepsPerFrame_ == 0;
  for (int i = 0; i < world.robotCount(); ++i) {
    const Player& p = match_.players[static_cast<std::size_t>(i)];
    if (frame && p.runtime) {
      const auto& board = p.runtime->cognition().blackboard();
      evaluation::TrapBelief b;
      if (board.has<BehaviorReport>()) b.state = receiveStateOf(board.get<BehaviorReport>());
      const BallModel& ball = board.get<BallModel>();
      b.seen = ball.seenThisFrame;
      b.xMm = ball.position.x - evaluation::TrapAttemptLog::kChestMm;
      // receive.lua's dx: mm per frame times 25 frames per s times 40 ms, i.e. mm per frame
      b.dxMm = ball.velocity.x;
      trapAttempts_->decide(world, i, b, simTime_);
    }
    const int arrivals = receptions_.arrivals(i);
    trapAttempts_->step(world, i, arrivals != arrivals_[static_cast<std::size_t>(i)], simTime_);
    arrivals_[static_cast<std::size_t>(i)] = arrivals;
  }
}

void MatchLoop::recordLocalization() {
  const sim::World& world = match_.world;
  const bool playing = match_.referee.inPlay();
  for (int i = 0; i < world.robotCount(); ++i) {
    const Player& p = match_.players[static_cast<std::size_t>(i)];
    const sim::SimRobot& r = world.robot(i);
    if (!p.runtime) continue;
    const auto& board = p.runtime->cognition().blackboard();
    const RobotPose& pose = board.get<RobotPose>();
    const bool counted = playing && !r.removed &&
                         localization_.add(i, simTime_, r.x, r.y, r.theta, pose.pose.x, pose.pose.y, pose.pose.theta);
    const GameState& game = board.get<GameState>();
    const Pose2& odometry = board.get<MotionInfo>().odometry;
    const auto& landmarks = board.get<LandmarkPercepts>();
    const auto& linePoints = board.get<LinePointPercepts>();
    LocalizationRow row{simTime_,
                        static_cast<int>(match_.referee.state()),
                        r.x,
                        r.y,
                        r.theta,
                        pose.pose.x,
                        pose.pose.y,
                        pose.pose.theta,
                        pose.confidence,
                        r.removed,
                        game.penalized,
                        r.fallen,
                        static_cast<int>(game.state),
                        static_cast<int>(landmarks.landmarks.size()),
                        static_cast<int>(linePoints.points.size()),
                        0,
                        0,
                        odometry.x,
                        odometry.y,
                        odometry.theta,
                        r.robotContactSteps,
                        counted};
    countBadPercepts(match_.field, r.x, r.y, r.theta, landmarks, linePoints, row.badLandmarks, row.badLinePoints);
    localizationSeries_.add(i, row);
  }
}

void MatchLoop::recordTrack() {
  const sim::World& world = match_.world;
  TrackSample s;
  s.t = simTime_;
  s.ballX = world.ballX();
  s.ballY = world.ballY();
  s.matchTime = match_.referee.matchTime();
  s.redScore = match_.referee.score(sim::Uniform::Red);
  s.blueScore = match_.referee.score(sim::Uniform::Blue);
  for (int i = 0; i < world.robotCount(); ++i)
    s.robots[static_cast<std::size_t>(i)] = {world.robot(i).x, world.robot(i).y, world.robot(i).theta};
  track_.samples.push_back(s);
}

void MatchLoop::showProgress(double fraction) const {
  if (isatty(STDERR_FILENO) == 0) return;
  const sim::Referee& referee = match_.referee;
  const int width = 40;
  const int filled = static_cast<int>(fraction * width);
  std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
            << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << static_cast<int>(fraction * 100)
            << "%  t=" << static_cast<int>(referee.matchTime()) << "s  red " << referee.score(sim::Uniform::Red)
            << " : " << referee.score(sim::Uniform::Blue) << " blue " << std::flush;
}

// --realtime: never ahead of the wall clock.
void MatchLoop::pace() const {
  if (!o_.realtime) return;
  const double ahead = simTime_ - seconds(wallStart_, Clock::now());
  if (ahead > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
}

}  // namespace trot::tools
