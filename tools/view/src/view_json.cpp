#include "trot/view/view_json.hpp"

#include <cmath>
#include <string>

#include "trot/firmware/log_json.hpp"
#include "trot/protocol/gamecontroller.hpp"

namespace trot::view {
namespace {
using nlohmann::json;

json pointJson(Vec2 p) { return {{"x", p.x}, {"y", p.y}}; }
json poseJson(Pose2 p) { return {{"x", p.x}, {"y", p.y}, {"theta", p.theta}}; }
double seconds(hal::TimeNs ns) { return static_cast<double>(ns) * 1e-9; }
std::string text(const auto& chars) { return firmware::toJson(chars).template get<std::string>(); }

std::string_view motionKindName(MotionKind kind) {
  switch (kind) {
    case MotionKind::Stand:
      return "stand";
    case MotionKind::Walk:
      return "walk";
    case MotionKind::Keyframe:
      return "keyframe";
    case MotionKind::SafeStance:
      return "safe_stance";
  }
  return "?";
}

json beliefJson(const firmware::RobotSnapshot& s) {
  return {
      {"pose",
       {{"x", s.pose.pose.x}, {"y", s.pose.pose.y}, {"theta", s.pose.pose.theta}, {"confidence", s.pose.confidence}}},
      {"ball",
       {{"x", s.ball.fieldPosition.x},
        {"y", s.ball.fieldPosition.y},
        {"seen", s.ball.seenThisFrame},
        {"age_s", seconds(s.ball.age)},
        {"confidence", s.ball.confidence}}},
      {"team_ball",
       {{"valid", s.teamBall.valid},
        {"x", s.teamBall.position.x},
        {"y", s.teamBall.position.y},
        {"contributors", s.teamBall.contributors}}}};
}

json behaviorJson(const firmware::RobotSnapshot& s) {
  const BehaviorReport& b = s.behavior;
  json j = {{"path", text(b.path)},           {"state", text(b.state)}, {"running", text(s.status.behavior)},
            {"safe_mode", s.status.safeMode}, {"reloads", b.reloads},   {"reload_failures", b.reloadFailures},
            {"tick_errors", b.tickErrors},    {"errors", b.errorCount}, {"tick_us", b.tickUs}};
  if (b.errorCount > 0)
    j["last_error"] = {{"file", text(b.errorFile)}, {"line", b.errorLine}, {"text", text(b.errorText)}};
  return j;
}

json messagesJson(const firmware::RobotSnapshot& s) {
  json mates = json::array();
  for (const Teammate& m : s.mates.mates)
    mates.push_back({{"player", m.player},
                     {"role", roleName(static_cast<PlayerRole>(m.role))},
                     {"pose", poseJson(m.pose)},
                     {"ball", pointJson(m.ball)},
                     {"ball_distance_mm", m.ballDistanceMm},
                     {"age_s", seconds(s.time - m.received)},
                     {"fallen", m.fallen}});
  return {{"sent", s.messagesSent}, {"heard", s.messagesHeard}, {"mates", mates}};
}

// What the robot saw this frame, counted; the camera frame (camera_frame.hpp) places each percept.
json perceptsJson(const firmware::RobotSnapshot& s) {
  const BallPercept& ball = s.ballPercept;
  return {{"ball", {{"seen", ball.seen}, {"distance_mm", ball.distanceMm}, {"bearing", ball.bearing}}},
          {"landmarks", s.landmarks.landmarks.size()},
          {"players", s.players.players.size()},
          {"line_points", s.linePoints.points.size()}};
}

}  // namespace

std::string_view roleName(PlayerRole role) {
  switch (role) {
    case PlayerRole::None:
      return "none";
    case PlayerRole::Goalie:
      return "goalie";
    case PlayerRole::Attacker:
      return "attacker";
    case PlayerRole::Supporter:
      return "supporter";
    case PlayerRole::Defender:
      return "defender";
  }
  return "?";
}

std::string robotName(bool red, int player) { return (red ? "red" : "blue") + std::to_string(player); }

json robotJson(const firmware::RobotSnapshot& s) {
  if (!s.valid) return {{"live", false}};
  const TeamMessageFields& m = s.message;
  return {
      {"live", true},
      {"cycle", s.cycle},
      {"time_s", seconds(s.time)},
      {"cycle_us", s.cycleUs},
      {"believed", beliefJson(s)},
      {"role", roleName(m.role)},
      {"intention", m.intention},
      {"chasing", m.chasing},
      {"kick_target", pointJson(m.kickTarget)},
      {"behavior", behaviorJson(s)},
      {"motion",
       {{"kind", motionKindName(s.motion.kind)}, {"walk", poseJson(s.motion.walk)}, {"name", text(s.motion.motion)}}},
      {"messages", messagesJson(s)},
      {"percepts", perceptsJson(s)},
      {"game",
       {{"state", protocol::gc::stateName(static_cast<protocol::gc::State>(s.game.state))},
        {"penalized", s.game.penalized},
        {"from_gamecontroller", s.game.fromGameController},
        {"message_budget", s.game.messageBudget}}}};
}

json truthJson(const FieldTruth& t) {
  json robots = json::array();
  for (int i = 0; i < t.robotCount; ++i) {
    const RobotTruth& r = t.robots[static_cast<std::size_t>(i)];
    robots.push_back({{"name", robotName(r.red, r.player)},
                      {"team", r.red ? "red" : "blue"},
                      {"player", r.player},
                      {"x", r.x},
                      {"y", r.y},
                      {"theta", r.theta},
                      {"fallen", r.fallen},
                      {"removed", r.removed},
                      {"external", r.external},
                      {"penalty", protocol::gc::penaltyName(r.penalty)},
                      {"penalty_s", r.secsTillUnpenalised}});
  }
  if (!t.refereed) return {{"time_s", t.time}, {"ball", {{"x", t.ballX}, {"y", t.ballY}}}, {"robots", robots}};
  return {{"time_s", t.time},
          {"match_time_s", t.matchTime},
          {"secs_remaining", t.secsRemaining},
          {"state", protocol::gc::stateName(static_cast<protocol::gc::State>(t.state))},
          {"half", t.firstHalf ? 1 : 2},
          {"in_play", t.inPlay},
          {"score", {{"red", t.redScore}, {"blue", t.blueScore}}},
          {"ball", {{"x", t.ballX}, {"y", t.ballY}}},
          {"robots", robots}};
}

json fieldJson(const FieldModel& field) {
  json lines = json::array();
  for (const LineSegment& l : field.lines()) lines.push_back({l.from.x, l.from.y, l.to.x, l.to.y});
  json goals = json::array();
  for (const GoalModel& g : field.goals)
    goals.push_back({{"x", g.x}, {"width", g.width}, {"depth", g.depth}, {"colour", symbolicColorName(g.colour)}});
  json beacons = json::array();
  for (const BeaconModel& b : field.beacons)
    beacons.push_back({{"x", b.position.x},
                       {"y", b.position.y},
                       {"top", symbolicColorName(b.top)},
                       {"bottom", symbolicColorName(b.bottom)}});
  return {{"name", field.name},
          {"length", field.length},
          {"width", field.width},
          {"fringe_side", field.fringeSide},
          {"fringe_end", field.fringeEnd},
          {"center_circle", field.centerCircleDiameter},
          {"line_width", field.lineWidth},
          {"ball_diameter", field.ballDiameter},
          {"lines", lines},
          {"goals", goals},
          {"beacons", beacons}};
}

}  // namespace trot::view
