#include "trot/sim/referee.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace trot::sim {
namespace gc = protocol::gc;
namespace {
constexpr double kBroadcastPeriodS = 0.5;  // the GameController sends twice a second
constexpr std::uint8_t colourOf(Uniform team) { return team == Uniform::Red ? gc::kColourRed : gc::kColourBlue; }
constexpr std::size_t slot(Uniform team) { return team == Uniform::Red ? 0 : 1; }
constexpr Uniform other(Uniform team) { return team == Uniform::Red ? Uniform::Blue : Uniform::Red; }
constexpr double kSettleInSetS = 0.5;  // robots may finish their last step when Set begins
}  // namespace

Referee::Referee(World& world, RefereeOptions options)
    : world_(world),
      options_(std::move(options)),
      plan_(loadKickoffPlan(options_.kickoffPath.empty() ? defaultKickoffPath() : options_.kickoffPath, world.field())) {
  data_.playersPerTeam = 4;
  data_.competitionType = 0;
  data_.gamePhase = 0;
  data_.firstHalf = 1;
  for (const Uniform team : order_) {
    auto& info = data_.teams[indexOf(team)];
    info.teamNumber = teamNumber(team);
    info.fieldPlayerColour = info.goalkeeperColour = colourOf(team);
  }
  for (auto& team : data_.teams) {
    team.messageBudget = options_.messageBudget;
    for (std::size_t p = data_.playersPerTeam; p < gc::kMaxPlayers; ++p) team.players[p].penalty = static_cast<std::uint8_t>(gc::Penalty::Substitute);
  }
  halfRemaining_ = options_.halfSeconds;
  goals_.reserve(64);
  whistles_.reserve(64);
  penalties_.reserve(256);
  setState(gc::State::Initial);
  placeForKickoff();
}

gc::RobotInfo& Referee::info(const SimRobot& robot) {
  return data_.teams[indexOf(robot.team)].players[static_cast<std::size_t>(std::clamp(robot.player, 1, 20) - 1)];
}

void Referee::kickoffPose(const KickoffPlan& plan, double own, int player, bool kicking, double& x, double& y,
                          double& theta) {
  // The slot is in the team frame (own goal at -x); a team defending +x stands turned by pi.
  const Pose2 slot = plan.slot(player, kicking);
  x = -own * static_cast<double>(slot.x);
  y = -own * static_cast<double>(slot.y);
  theta = static_cast<double>(slot.theta) + (own < 0.0 ? 0.0 : 3.14159265358979);
  if (theta > 3.14159265358979) theta -= 2.0 * 3.14159265358979;
}

void Referee::kickoffPose(const FieldModel& field, double own, int player, bool kicking, double& x, double& y,
                          double& theta) {
  static const KickoffPlan plan = loadKickoffPlan(defaultKickoffPath(), field);
  kickoffPose(plan, own, player, kicking, x, y, theta);
}

void Referee::setState(gc::State state) {
  if (state != gc::State::Set) whistled_ = false;
  data_.state = state;
  stateTime_ = 0.0;
  sinceBroadcast_ = 1e9;  // announce the change at once
}

void Referee::placeForKickoff() {
  for (int i = 0; i < world_.robotCount(); ++i) {
    SimRobot& r = world_.robot(i);
    if (r.removed && penaltyLeft_[static_cast<std::size_t>(i)] <= 0.0) continue;  // gone for good
    double x = 0, y = 0, theta = 0;
    kickoffPose(plan_, ownGoalSign(r.team), r.player, r.team == kickingTeam_, x, y, theta);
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
      stepSet(dt);
      break;
    case gc::State::Playing:
      playOn(dt);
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

// Set: robots stand; after setSeconds the referee whistles and the ball is in play, while the
// packets say Set for whistleToPlayingSeconds more, as the real GameController's do.
void Referee::stepSet(double dt) {
  if (whistled_) {
    playOn(dt);
    if (data_.state == gc::State::Set && stateTime_ >= options_.setSeconds + options_.whistleToPlayingSeconds)
      setState(gc::State::Playing);
    return;
  }
  world_.placeBall(0.0, 0.0);
  if (stateTime_ >= kSettleInSetS && stateTime_ - dt < kSettleInSetS) {
    for (int i = 0; i < world_.robotCount(); ++i)
      setPosition_[static_cast<std::size_t>(i)] = {world_.robot(i).x, world_.robot(i).y};
  }
  if (stateTime_ > kSettleInSetS) checkMotionInSet();
  if (stateTime_ >= options_.setSeconds) {
    whistled_ = true;
    whistles_.push_back(world_.time());
    world_.sound().refereeWhistle(world_.time());
  }
}

void Referee::playOn(double dt) {
  matchTime_ += dt;
  halfRemaining_ -= dt;
  checkBall();
  checkPenalties(dt);
  if (halfRemaining_ <= 0.0 && data_.state != gc::State::Ready) endHalf();
}

void Referee::endHalf() {
  if (data_.firstHalf == 0) {
    halfRemaining_ = 0.0;
    setState(gc::State::Finished);
    return;
  }
  data_.firstHalf = 0;
  halfRemaining_ = options_.halfSeconds;
  kickingTeam_ = other(kickingTeam_);
  releasePenalties();
  changeEnds();
  placeForKickoff();
  setState(gc::State::Initial);
}

// Half time: the teams change ends; the GameController lists them the other way round and keeps
// their colours, so the team listed first still defends the same goal.
void Referee::changeEnds() {
  negativeXDefender_ = other(negativeXDefender_);
  std::swap(order_[0], order_[1]);
  std::swap(data_.teams[0], data_.teams[1]);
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
    if (!overBudget_[slot(scorer)]) ++data_.teams[indexOf(scorer)].score;
    kickingTeam_ = other(scorer);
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
    penalise(i, penalty, options_.penaltySeconds);
  }
}

// Before the whistle no robot may walk: one that has moved from where it stood half a second
// into Set is penalised (a false start, e.g. on a whistle from the next field).
void Referee::checkMotionInSet() {
  for (int i = 0; i < world_.robotCount(); ++i) {
    const SimRobot& r = world_.robot(i);
    const auto& at = setPosition_[static_cast<std::size_t>(i)];
    if (r.removed || std::hypot(r.x - at[0], r.y - at[1]) <= options_.setMotionToleranceMm) continue;
    penalise(i, gc::Penalty::IllegalMotionInSet, options_.illegalMotionSeconds);
  }
}

void Referee::penalise(int robot, gc::Penalty penalty, double seconds) {
  SimRobot& r = world_.robot(robot);
  const auto idx = static_cast<std::size_t>(robot);
  penalties_.push_back({r.team, r.player, penalty, matchTime_});
  penaltyLeft_[idx] = seconds;
  inGoalBox_[idx] = 0.0;
  info(r).penalty = static_cast<std::uint8_t>(penalty);
  info(r).secsTillUnpenalised = static_cast<std::uint8_t>(std::ceil(seconds));
  world_.setRemoved(robot, true);
}

void Referee::countTeamMessage(Uniform team) {
  if (data_.state != gc::State::Ready && data_.state != gc::State::Set && data_.state != gc::State::Playing) return;
  ++messages_[slot(team)];
  auto& info = data_.teams[indexOf(team)];
  if (info.messageBudget > 0) {
    --info.messageBudget;
    return;
  }
  // Over the budget: the real GameController takes the team's goals away.
  overBudget_[slot(team)] = true;
  info.score = 0;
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
  // The real GameController counts Ready down in secondaryTime and sends 0 in Set.
  data_.secondaryTime =
      static_cast<std::int16_t>(data_.state == gc::State::Ready ? std::ceil(options_.readySeconds - stateTime_) : 0.0);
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
