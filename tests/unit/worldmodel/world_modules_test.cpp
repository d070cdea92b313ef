#include "trot/worldmodel/world_modules.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bitset>
#include <cmath>
#include <memory>
#include <string>

#include "trot/firmware/config_schema.hpp"
#include "trot/framework/field_model.hpp"
#include "trot/framework/kickoff_plan.hpp"
#include "trot/protocol/gamecontroller.hpp"
#include "trot/representations/behavior.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/motion.hpp"
#include "trot/representations/network.hpp"
#include "trot/representations/percepts.hpp"
#include "trot/representations/world.hpp"
#include "trot/worldmodel/observation_model.hpp"
#include "trot/worldmodel/team_message.hpp"

namespace trot::worldmodel {
namespace {

// Runs one module on its own blackboard, as the pipeline would, with every optional read present.
struct Harness {
  explicit Harness(std::unique_ptr<Module> m) : module(std::move(m)) {
    module->declare(declarations);
    declarations.resolveOptionalReads(std::bitset<kMaxRepresentations>().set());
    declarations.createAll(blackboard);
    blackboard.add<FrameInfo>();
    module->start(blackboard);
  }
  void run(hal::TimeNs time) {
    blackboard.get<FrameInfo>().time = time;
    ModuleContext context(blackboard, declarations, module->name());
    module->run(context);
  }
  std::unique_ptr<Module> module;
  Declarations declarations;
  Blackboard blackboard;
};

struct Env {
  ConfigSchema schema = firmware::makeConfigSchema();
  Config config{schema};
  ModuleEnvironment env() const { return {config, 7, 3, 2, ""}; }
};

constexpr hal::TimeNs kFrame = 40 * hal::kNsPerMs;

TEST(TeamMessage, RoundTripsWithinTheWireResolution) {
  TeamMessage m;
  m.team = 3;
  m.player = 2;
  m.sequence = 513;
  m.pose = {-1234.4F, 987.6F, -2.5F};
  m.poseConfidence = 0.8F;
  m.ballValid = true;
  m.ball = {100.0F, -50.0F};
  m.ballVelocity = {-700.0F, 300.0F};
  m.ballAgeMs = 120;
  m.ballConfidence = 0.5F;
  m.role = 2;
  m.modifiedBallDistanceMm = 812.0F;
  m.chasing = true;
  m.strategy = 4;
  m.formationPosition = 1;
  m.intention = 2;
  m.kickTarget = {2700.0F, 0.0F};
  std::array<std::uint8_t, 128> bytes{};
  ASSERT_EQ(encodeTeamMessage(m, bytes.data(), bytes.size()), kTeamMessageSize);
  TeamMessage d;
  ASSERT_EQ(decodeTeamMessage(bytes.data(), kTeamMessageSize, d), TeamMessageStatus::Ok);
  EXPECT_EQ(d.team, 3);
  EXPECT_EQ(d.player, 2);
  EXPECT_EQ(d.sequence, 513);
  EXPECT_NEAR(d.pose.x, -1234.0F, 0.51F);
  EXPECT_NEAR(d.pose.y, 988.0F, 0.51F);
  EXPECT_NEAR(d.pose.theta, -2.5F, 1e-4F);
  EXPECT_NEAR(d.poseConfidence, 0.8F, 1.0F / 255.0F);
  EXPECT_TRUE(d.ballValid);
  EXPECT_FLOAT_EQ(d.ball.x, 100.0F);
  EXPECT_FLOAT_EQ(d.ballVelocity.x, -700.0F);
  EXPECT_EQ(d.ballAgeMs, 120U);
  EXPECT_EQ(d.role, 2);
  EXPECT_FLOAT_EQ(d.modifiedBallDistanceMm, 812.0F);
  EXPECT_TRUE(d.chasing);
  EXPECT_EQ(d.strategy, 4);
  EXPECT_EQ(d.intention, 2);
  EXPECT_FLOAT_EQ(d.kickTarget.x, 2700.0F);
  EXPECT_LT(encodeTeamMessage(m, bytes.data(), kTeamMessageSize - 1), 1U);
}

TEST(TeamMessage, BadPacketsAreRefused) {
  TeamMessage m;
  m.player = 1;
  m.pose = {std::nanf(""), 1e9F, 100.0F};  // not finite, huge: clamped and sent with 0 confidence
  m.poseConfidence = 1.0F;
  std::array<std::uint8_t, kTeamMessageSize> bytes{};
  encodeTeamMessage(m, bytes.data(), bytes.size());
  TeamMessage d;
  ASSERT_EQ(decodeTeamMessage(bytes.data(), bytes.size(), d), TeamMessageStatus::Ok);
  EXPECT_EQ(d.poseConfidence, 0.0F);
  EXPECT_FLOAT_EQ(d.pose.y, 32767.0F);
  EXPECT_TRUE(std::isfinite(d.pose.theta));
  EXPECT_EQ(decodeTeamMessage(bytes.data(), bytes.size() - 1, d), TeamMessageStatus::WrongSize);
  auto corrupt = bytes;
  corrupt[0] = 'X';
  EXPECT_EQ(decodeTeamMessage(corrupt.data(), corrupt.size(), d), TeamMessageStatus::BadHeader);
  corrupt = bytes;
  corrupt[3] = 9;
  EXPECT_EQ(decodeTeamMessage(corrupt.data(), corrupt.size(), d), TeamMessageStatus::BadVersion);
  corrupt = bytes;
  corrupt[12] ^= 0x40;
  EXPECT_EQ(decodeTeamMessage(corrupt.data(), corrupt.size(), d), TeamMessageStatus::BadChecksum);
}

void deliver(Blackboard& bb, const TeamMessage& m, std::uint16_t port) {
  std::array<std::uint8_t, kTeamMessageSize> bytes{};
  encodeTeamMessage(m, bytes.data(), bytes.size());
  bb.get<NetworkInbox>().pool.add(port, bytes.data(), bytes.size());
}

TEST(TeamReceiver, KeepsMatesAndDropsTheSilentOnes) {
  Env e;
  Harness h(makeTeamReceiver(e.env()));
  h.blackboard.get<RobotIdentity>() = {3, 2};
  TeamMessage mate;
  mate.team = 3;
  mate.player = 4;
  mate.ballValid = true;
  mate.ballConfidence = 1.0F;
  mate.ball = {500.0F, 200.0F};
  deliver(h.blackboard, mate, 10003);
  TeamMessage foreign = mate;
  foreign.team = 5;
  deliver(h.blackboard, foreign, 10003);  // wrong team on our port
  deliver(h.blackboard, mate, 10005);     // another team's port
  TeamMessage self = mate;
  self.player = 2;
  deliver(h.blackboard, self, 10003);
  h.run(kFrame);
  const auto& states = h.blackboard.get<TeammateStates>();
  ASSERT_EQ(states.mates.size(), 1U);
  EXPECT_EQ(states.mates[0].player, 4);
  EXPECT_FLOAT_EQ(states.mates[0].ball.x, 500.0F);
  h.blackboard.get<NetworkInbox>().pool.clear();
  h.run(kFrame + 11900 * hal::kNsPerMs);  // silent for 11.9 s < worldmodel.teammate_timeout_s: kept
  EXPECT_EQ(h.blackboard.get<TeammateStates>().mates.size(), 1U);
  h.run(kFrame + 12100 * hal::kNsPerMs);  // past the timeout: dropped
  EXPECT_EQ(h.blackboard.get<TeammateStates>().mates.size(), 0U);
}

TEST(TeamSender, SendsAtItsPeriodOnTheTeamPort) {
  Env e;
  Harness h(makeTeamSender(e.env()));
  h.blackboard.get<RobotIdentity>() = {3, 2};
  h.blackboard.get<RobotPose>().pose = {100.0F, 200.0F, 0.0F};
  h.blackboard.get<TeamMessageFields>().role = PlayerRole::Defender;
  int sent = 0;
  for (int f = 0; f < 25; ++f) {
    h.run(f * kFrame);
    const auto& pool = h.blackboard.get<NetworkOutbox>().pool;
    if (pool.packets.empty()) continue;
    ++sent;
    ASSERT_EQ(pool.packets[0].port, 10003);
    TeamMessage d;
    ASSERT_EQ(decodeTeamMessage(pool.data(pool.packets[0]), pool.packets[0].size, d), TeamMessageStatus::Ok);
    EXPECT_EQ(d.player, 2);
    EXPECT_EQ(d.role, static_cast<std::uint8_t>(PlayerRole::Defender));
    EXPECT_FLOAT_EQ(d.pose.x, 100.0F);
  }
  EXPECT_EQ(sent, 5);  // 1 s at 200 ms
}

TEST(TeamBallLocator, WorksWithoutMessagesAndFusesMates) {
  Env e;
  Harness h(makeTeamBallLocator(e.env()));
  h.run(kFrame);
  EXPECT_FALSE(h.blackboard.get<TeamBall>().valid);  // nothing known at all
  auto& own = h.blackboard.get<BallModel>();
  own.fieldPosition = {1000.0F, 0.0F};
  own.confidence = 1.0F;
  h.blackboard.get<RobotPose>().confidence = 1.0F;
  h.run(2 * kFrame);
  EXPECT_TRUE(h.blackboard.get<TeamBall>().valid);
  EXPECT_FLOAT_EQ(h.blackboard.get<TeamBall>().position.x, 1000.0F);
  EXPECT_EQ(h.blackboard.get<TeamBall>().contributors, 1);
  Teammate mate;
  mate.player = 3;
  mate.ball = {1200.0F, 0.0F};
  mate.ballConfidence = 1.0F;
  mate.poseConfidence = 1.0F;
  mate.received = 2 * kFrame;
  h.blackboard.get<TeammateStates>().mates.push_back(mate);
  h.run(2 * kFrame);
  EXPECT_NEAR(h.blackboard.get<TeamBall>().position.x, 1100.0F, 1.0F);
  EXPECT_EQ(h.blackboard.get<TeamBall>().contributors, 2);
  own.confidence = 0.0F;  // we lost it: the mate's ball alone
  h.run(2 * kFrame);
  EXPECT_NEAR(h.blackboard.get<TeamBall>().position.x, 1200.0F, 1.0F);
}

TEST(BallLocator, TracksAndPredictsThroughUnseenFrames) {
  Env e;
  Harness h(makeBallLocator(e.env()));
  auto& percept = h.blackboard.get<BallPercept>();
  for (int f = 0; f < 30; ++f) {
    percept.seen = f < 20;
    percept.position = {2000.0F - 30.0F * static_cast<float>(f), 100.0F};
    percept.confidence = 1.0F;
    h.run(f * kFrame);
  }
  const auto& ball = h.blackboard.get<BallModel>();
  EXPECT_FALSE(ball.seenThisFrame);
  EXPECT_EQ(ball.age, 10 * kFrame);
  EXPECT_NEAR(ball.position.x, 2000.0F - 30.0F * 29.0F, 120.0F);
  EXPECT_NEAR(ball.velocity.x, -30.0F, 10.0F);
  EXPECT_GT(ball.confidence, 0.8F);
  // The robot turns left a quarter: the ball, ahead before, is now to its right.
  h.blackboard.get<MotionInfo>().odometry = {0.0F, 0.0F, 1.5707963F};
  percept.seen = false;
  h.run(30 * kFrame);
  EXPECT_LT(h.blackboard.get<BallModel>().position.y, -500.0F);
}

// A ball rolling at 750 mm/s is seen for 20 frames, then lost for 5 s. The carpet stops it where
// exp(-0.5 t) says (the default friction), not 3.75 m further on as at constant velocity.
Vec2 ballAfterFiveSecondsUnseen(const std::string& frictionPerS, Vec2* velocity) {
  Env e;
  e.config.applyOverride("worldmodel.ball_roll_friction_per_s=" + frictionPerS);
  Harness h(makeBallLocator(e.env()));
  auto& percept = h.blackboard.get<BallPercept>();
  percept.confidence = 1.0F;
  for (int f = 0; f < 20 + 125; ++f) {
    percept.seen = f < 20;
    percept.position = {2000.0F - 30.0F * static_cast<float>(f), 100.0F};
    h.run(f * kFrame);
  }
  *velocity = h.blackboard.get<BallModel>().velocity;
  return h.blackboard.get<BallModel>().position;
}

TEST(BallLocator, AnUnseenBallSlowsByTheCarpetsFriction) {
  Vec2 velocity;
  // 1430 mm at the last sighting, then sum over k = 1..125 of 30 * exp(-0.02 k) = 1363 mm.
  const Vec2 stopped = ballAfterFiveSecondsUnseen("0.5", &velocity);
  EXPECT_NEAR(stopped.x, 1430.0F - 1363.0F, 150.0F);
  EXPECT_NEAR(stopped.y, 100.0F, 100.0F);
  EXPECT_NEAR(velocity.x, -30.0F * std::exp(-2.5F), 1.5F);
  // Friction 0 keeps the tracker's constant-velocity prediction (1430 - 125 * 30 = -2320, less what
  // the samples' diffusion loses over 125 frames).
  const Vec2 coasting = ballAfterFiveSecondsUnseen("0", &velocity);
  EXPECT_LT(coasting.x, stopped.x - 1500.0F);
  EXPECT_NEAR(velocity.x, -30.0F, 10.0F);
}

TEST(SelfLocator, WritesAFinitePoseFromPercepts) {
  Env e;
  Harness h(makeSelfLocator(e.env()));
  auto& landmarks = h.blackboard.get<LandmarkPercepts>();
  landmarks.landmarks.push_back({LandmarkType::GoalCenter, 1, 0.0F, 0.0F, 0.05F, 0.0F, 1.0F});
  for (int f = 0; f < 10; ++f) h.run(f * kFrame);
  const auto& pose = h.blackboard.get<RobotPose>();
  EXPECT_TRUE(std::isfinite(pose.pose.x) && std::isfinite(pose.pose.theta));
  EXPECT_GE(pose.confidence, 0.0F);
}

// The GameController ends the penalty: the referee has put the robot back at the halfway line
// of its own half (red defends +x), on a touchline, facing across the field. The pose is there
// at once, before any landmark is seen.
TEST(SelfLocator, PenaltyReturnPutsThePoseAtTheOwnHalfsReturnPoses) {
  Env e;
  Harness h(makeSelfLocator(e.env()));
  const FieldModel field = loadField(defaultFieldPath());
  auto& game = h.blackboard.get<GameState>();
  game.fromGameController = true;
  game.ownGoalSign = 1.0F;  // defending the goal at +x
  game.state = GamePhaseState::Playing;
  game.penalized = true;
  for (int f = 0; f < 5; ++f) h.run(f * kFrame);
  game.penalized = false;
  h.run(5 * kFrame);
  const auto& pose = h.blackboard.get<RobotPose>().pose;
  const float own = game.ownGoalSign;
  EXPECT_NEAR(pose.x, own * 500.0F, 150.0F);
  EXPECT_NEAR(std::fabs(pose.y), field.halfWidth() - 100.0F, 150.0F);
  EXPECT_NEAR(pose.theta, pose.y > 0.0F ? -1.5708F : 1.5708F, 0.2F);
  EXPECT_NE(h.module->statsJson().find("\"penalty_return_resets\": 1"), std::string::npos);
}

// A robot seen very near marks contact for contact_hold_s; one farther away does not (the key is
// off by default).
TEST(SelfLocator, ARobotSeenVeryNearMeansContactForAWhile) {
  auto contactUpdates = [](float distanceMm, const std::string& off) {
    Env e;
    if (!off.empty()) e.config.applyOverride(off);
    Harness h(makeSelfLocator(e.env()));
    auto& players = h.blackboard.get<PlayerPercepts>();
    players.players.push_back({true, 0.1F, distanceMm, 0.9F});
    h.run(0);
    players.players.clear();
    for (int f = 1; f < 50; ++f) h.run(f * kFrame);  // 2 s, the sighting 1 s held
    const std::string stats = h.module->statsJson();
    const auto at = stats.find("\"contact_updates\": ");
    return at == std::string::npos ? -1 : std::stoi(stats.substr(at + 19));
  };
  EXPECT_EQ(contactUpdates(300.0F, "worldmodel.contact_distance_mm=400"), 26);  // frames 0..25: 0 to 1.0 s
  EXPECT_EQ(contactUpdates(900.0F, "worldmodel.contact_distance_mm=400"), 0);
  EXPECT_EQ(contactUpdates(300.0F, ""), 0);  // off by default
}

// The ball seen in a frame is set against the teammates' ball only when a mate that trusts its pose
// saw the ball lately (worldmodel.team_ball_*); switched off, never.
TEST(SelfLocator, TheTeamsBallIsUsedOnlyFromConfidentFreshTeammates) {
  auto teamBallUpdates = [](float poseConfidence, hal::TimeNs ballAge, bool seen, const std::string& set) {
    Env e;
    if (!set.empty()) e.config.applyOverride(set);
    Harness h(makeSelfLocator(e.env()));
    auto& ball = h.blackboard.get<BallPercept>();
    ball.seen = seen;
    ball.bearing = 0.2F;
    ball.distanceMm = 800.0F;
    ball.position = {800.0F * std::cos(0.2F), 800.0F * std::sin(0.2F)};
    Teammate mate;
    mate.player = 1;
    mate.pose = {-500.0F, 0.0F, 0.0F};
    mate.poseConfidence = poseConfidence;
    mate.ball = {300.0F, 100.0F};
    mate.ballConfidence = 0.9F;
    mate.ballAge = ballAge;
    for (int f = 0; f < 10; ++f) {
      mate.received = f * kFrame;
      auto& team = h.blackboard.get<TeammateStates>();
      team.mates.resize(0);
      team.mates.push_back(mate);
      h.run(f * kFrame);
    }
    const std::string stats = h.module->statsJson();
    const auto at = stats.find("\"team_ball_updates\": ");
    return at == std::string::npos ? -1 : std::stoi(stats.substr(at + 21));
  };
  EXPECT_EQ(teamBallUpdates(0.8F, 100 * hal::kNsPerMs, true, ""), 10);
  EXPECT_EQ(teamBallUpdates(0.3F, 100 * hal::kNsPerMs, true, ""), 0);   // the mate does not trust its pose
  EXPECT_EQ(teamBallUpdates(0.8F, 900 * hal::kNsPerMs, true, ""), 0);   // it saw the ball too long ago
  EXPECT_EQ(teamBallUpdates(0.8F, 100 * hal::kNsPerMs, false, ""), 0);  // this robot does not see it
  EXPECT_EQ(teamBallUpdates(0.8F, 100 * hal::kNsPerMs, true, "worldmodel.team_ball_observation=false"), 0);
}

// In SET the robot stands at its kick-off slot (data/kickoff/fll2006.yaml, team frame): on the way
// into SET the pose goes there, for the own half (red defends +x: the slot turned by pi) and for
// whether the team has the kick-off. Switched off, nothing happens.
TEST(SelfLocator, EnteringSetPutsThePoseAtThePlayersKickoffSlot) {
  const FieldModel field = loadField(defaultFieldPath());
  const KickoffPlan plan = loadKickoffPlan(defaultKickoffPath(), field);
  struct Case {
    float ownGoalSign;
    int player;
    bool kicking;
  };
  for (const Case c : {Case{1.0F, 3, false}, Case{-1.0F, 4, true}, Case{-1.0F, 4, false}}) {
    for (bool on : {true, false}) {
      Env e;
      e.config.applyOverride(std::string("worldmodel.kickoff_reset=") + (on ? "true" : "false"));
      Harness h(makeSelfLocator(e.env()));
      h.blackboard.get<RobotIdentity>().player = static_cast<std::uint8_t>(c.player);
      auto& game = h.blackboard.get<GameState>();
      game.fromGameController = true;
      game.ownGoalSign = c.ownGoalSign;
      game.ourKickOff = c.kicking;
      game.state = GamePhaseState::Ready;
      for (int f = 0; f < 5; ++f) h.run(f * kFrame);
      game.state = GamePhaseState::Set;
      h.run(5 * kFrame);
      const Pose2 slot = teamFrameOf(game).pose(plan.slot(c.player, c.kicking));
      EXPECT_GT(slot.x * c.ownGoalSign, 0.0F);  // in the own half
      const auto& pose = h.blackboard.get<RobotPose>().pose;
      const float error = std::hypot(pose.x - slot.x, pose.y - slot.y);
      if (on) {
        EXPECT_LT(error, 100.0F) << c.player;
        EXPECT_LT(std::fabs(wrapAngle(pose.theta - slot.theta)), 0.1F);
        EXPECT_NE(h.module->statsJson().find("\"kickoff_seeds\": 1"), std::string::npos);
      } else {
        EXPECT_GT(error, 100.0F) << c.player;  // the uniform start, far from any one slot
        EXPECT_NE(h.module->statsJson().find("\"kickoff_seeds\": 0"), std::string::npos);
      }
    }
  }
}

}  // namespace
}  // namespace trot::worldmodel
