#include "trot/sim/referee.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace trot::sim {
namespace gc = protocol::gc;
namespace {
constexpr double kBroadcastPeriodS = 0.5;  // the GameController sends twice a second
constexpr std::uint8_t colourOf(Uniform team) { return team == Uniform::Red ? gc::kColourRed : gc::kColourBlue; }
// The league's rule (trot/protocol/gamecontroller.hpp): blue defends -x, red defends +x.
double ownGoalSign(Uniform team) { return gc::ownGoalSign(colourOf(team)); }
}  // namespace

Referee::Referee(World& world, RefereeOptions options)
    : world_(world),
      options_(std::move(options)),
      plan_(loadKickoffPlan(options_.kickoffPath.empty() ? defaultKickoffPath() : options_.kickoffPath, world.field())) {
  data_.playersPerTeam = 4;
  data_.competitionType = 0;
  data_.gamePhase = 0;
  data_.firstHalf = 1;
  data_.teams[0].teamNumber = options_.redTeam;
  data_.teams[0].fieldPlayerColour = data_.teams[0].goalkeeperColour = gc::kColourRed;
  data_.teams[1].teamNumber = options_.blueTeam;
  data_.teams[1].fieldPlayerColour = data_.teams[1].goalkeeperColour = gc::kColourBlue;
  for (auto& team : data_.teams) {
    team.messageBudget = 1200;
    for (std::size_t p = data_.playersPerTeam; p < gc::kMaxPlayers; ++p) team.players[p].penalty = static_cast<std::uint8_t>(gc::Penalty::Substitute);
  }
  halfRemaining_ = options_.halfSeconds;
  goals_.reserve(64);
  penalties_.reserve(256);
  setState(gc::State::Initial);
  placeForKickoff();
}

gc::RobotInfo& Referee::info(const SimRobot& robot) {
  return data_.teams[robot.team == Uniform::Red ? 0 : 1].players[static_cast<std::size_t>(std::clamp(robot.player, 1, 20) - 1)];
}

void Referee::kickoffPose(const KickoffPlan& plan, Uniform team, int player, bool kicking, double& x, double& y,
                          double& theta) {
  // The slot is in the team frame (own goal at -x); a team defending +x stands turned by pi.
  const double own = ownGoalSign(team);
  const Pose2 slot = plan.slot(player, kicking);
  x = -own * static_cast<double>(slot.x);
  y = -own * static_cast<double>(slot.y);
  theta = static_cast<double>(slot.theta) + (own < 0.0 ? 0.0 : 3.14159265358979);
  if (theta > 3.14159265358979) theta -= 2.0 * 3.14159265358979;
}

void Referee::kickoffPose(const FieldModel& field, Uniform team, int player, bool kicking, double& x, double& y,
                          double& theta) {
  static const KickoffPlan plan = loadKickoffPlan(defaultKickoffPath(), field);
  kickoffPose(plan, team, player, kicking, x, y, theta);
}

void Referee::setState(gc::State state) {
  data_.state = state;
  stateTime_ = 0.0;
  sinceBroadcast_ = 1e9;  // announce the change at once
}

void Referee::placeForKickoff() {
  for (int i = 0; i < world_.robotCount(); ++i) {
    SimRobot& r = world_.robot(i);
    if (r.removed && penaltyLeft_[static_cast<std::size_t>(i)] <= 0.0) continue;  // gone for good
    double x = 0, y = 0, theta = 0;
    kickoffPose(plan_, r.team, r.player, r.team == kickingTeam_, x, y, theta);
    world_.placeRobot(i, x, y, theta);
  }
  world_.placeBall(0.0, 0.0);
  data_.kickingTeam = teamNumber(kickingTeam_);
}

bool Referee::step(double dt) {
  stateTime_ += dt;
  switch (data_.state) {
    case gc::State::Initial:
      if (stateTime_ >= options_.initialSeconds) setState(gc::State::Ready);
      break;
    case gc::State::Ready:
      if (stateTime_ >= options_.readySeconds) {
        placeForKickoff();
        setState(gc::State::Set);
      }
      break;
    case gc::State::Set:
      world_.placeBall(0.0, 0.0);
      if (stateTime_ >= options_.setSeconds) setState(gc::State::Playing);
      break;
    case gc::State::Playing:
      matchTime_ += dt;
      halfRemaining_ -= dt;
      checkBall();
      checkPenalties(dt);
      if (halfRemaining_ <= 0.0) {
        if (data_.firstHalf != 0) {
          data_.firstHalf = 0;
          halfRemaining_ = options_.halfSeconds;
          kickingTeam_ = kickingTeam_ == Uniform::Red ? Uniform::Blue : Uniform::Red;
          releasePenalties();
          placeForKickoff();
          setState(gc::State::Initial);
        } else {
          halfRemaining_ = 0.0;
          setState(gc::State::Finished);
        }
      }
      break;
    case gc::State::Finished:
    case gc::State::Standby:
      break;
  }
  sinceBroadcast_ += dt;
  if (sinceBroadcast_ < kBroadcastPeriodS) return false;
  sinceBroadcast_ = 0.0;
  encode();
  return true;
}

void Referee::checkBall() {
  const FieldModel& f = world_.field();
  const double bx = world_.ballX(), by = world_.ballY();
  const double r = f.ballDiameter / 2.0;
  if (std::abs(bx) > f.halfLength() + r && std::abs(by) < f.goals[0].width / 2.0) {
    // Goal: the ball wholly over the goal line between the posts.
    const double end = bx > 0.0 ? 1.0 : -1.0;
    const Uniform scorer = ownGoalSign(Uniform::Red) == end ? Uniform::Blue : Uniform::Red;  // the end's defender concedes
    GoalRecord goal{scorer, matchTime_, 0, false};
    if (world_.lastTouch() >= 0) {
      const SimRobot& toucher = world_.robot(world_.lastTouch());
      goal.player = toucher.player;
      goal.ownGoal = toucher.team != scorer;
    }
    goals_.push_back(goal);
    ++data_.teams[scorer == Uniform::Red ? 0 : 1].score;
    kickingTeam_ = scorer == Uniform::Red ? Uniform::Blue : Uniform::Red;
    placeForKickoff();
    setState(gc::State::Ready);
    return;
  }
  if (std::abs(bx) > f.halfLength() + r || std::abs(by) > f.halfWidth() + r) {
    // Ball out: back onto the field 1 m towards the half of the team that touched it last.
    ++ballOuts_;
    double toward = 0.0;
    if (world_.lastTouch() >= 0) toward = ownGoalSign(world_.robot(world_.lastTouch()).team);
    const double x = std::clamp(bx + toward * 1000.0, -f.halfLength() + 400.0, f.halfLength() - 400.0);
    const double y = std::clamp(by, -f.halfWidth() + 400.0, f.halfWidth() - 400.0);
    world_.placeBall(x, y);
  }
}

void Referee::checkPenalties(double dt) {
  const FieldModel& f = world_.field();
  for (int i = 0; i < world_.robotCount(); ++i) {
    SimRobot& r = world_.robot(i);
    const auto idx = static_cast<std::size_t>(i);
    if (r.removed) {
      if (penaltyLeft_[idx] > 0.0) {
        penaltyLeft_[idx] -= dt;
        info(r).secsTillUnpenalised = static_cast<std::uint8_t>(std::ceil(std::max(0.0, penaltyLeft_[idx])));
        if (penaltyLeft_[idx] <= 0.0) {
          // Back in at the halfway line of its own half, on the side away from the ball.
          const double side = world_.ballY() > 0 ? -1.0 : 1.0;
          world_.setRemoved(i, false);
          world_.placeRobot(i, ownGoalSign(r.team) * 500.0, side * (f.halfWidth() - 100.0), -side * 1.5708);
          info(r) = gc::RobotInfo{};
        }
      }
      continue;
    }
    gc::Penalty penalty = gc::Penalty::None;
    const double own = ownGoalSign(r.team);
    const bool inOwnBox = r.x * own > f.halfLength() - f.goalBoxDepth && std::abs(r.y) < f.goalBoxWidth / 2.0;
    inGoalBox_[idx] = inOwnBox && r.player != 1 ? inGoalBox_[idx] + dt : 0.0;
    if (inGoalBox_[idx] > options_.illegalDefenderSeconds) penalty = gc::Penalty::IllegalPosition;
    if (std::abs(r.x) > f.halfLength() + 150.0 || std::abs(r.y) > f.halfWidth() + 150.0) penalty = gc::Penalty::LeavingTheField;
    if (penalty == gc::Penalty::None) continue;
    penalties_.push_back({r.team, r.player, penalty, matchTime_});
    penaltyLeft_[idx] = options_.penaltySeconds;
    inGoalBox_[idx] = 0.0;
    info(r).penalty = static_cast<std::uint8_t>(penalty);
    info(r).secsTillUnpenalised = static_cast<std::uint8_t>(options_.penaltySeconds);
    world_.setRemoved(i, true);
  }
}

void Referee::releasePenalties() {
  for (int i = 0; i < world_.robotCount(); ++i) {
    const auto idx = static_cast<std::size_t>(i);
    if (penaltyLeft_[idx] <= 0.0) continue;
    penaltyLeft_[idx] = 0.0;
    world_.setRemoved(i, false);
    info(world_.robot(i)) = gc::RobotInfo{};
  }
}

void Referee::encode() {
  ++data_.packetNumber;
  data_.secsRemaining = static_cast<std::int16_t>(std::ceil(halfRemaining_));
  data_.secondaryTime = static_cast<std::int16_t>(data_.state == gc::State::Ready   ? std::ceil(options_.readySeconds - stateTime_)
                                                  : data_.state == gc::State::Set ? std::ceil(options_.setSeconds - stateTime_)
                                                                                   : 0.0);
  gc::encode(data_, bytes_);
}

void Referee::withdraw(int robot) {
  if (robot < 0 || robot >= world_.robotCount()) return;
  penaltyLeft_[static_cast<std::size_t>(robot)] = 0.0;
  world_.setRemoved(robot, true);
  info(world_.robot(robot)).penalty = static_cast<std::uint8_t>(gc::Penalty::RequestForPickup);
  info(world_.robot(robot)).secsTillUnpenalised = 0;
  encode();
}

void Referee::receiveReturn(const std::uint8_t* bytes, std::size_t size) {
  gc::ReturnData back;
  if (gc::parseReturn(bytes, size, back).ok() && (back.teamNum == options_.redTeam || back.teamNum == options_.blueTeam))
    ++returnsAccepted_;
  else
    ++returnsDropped_;
}

}  // namespace trot::sim
