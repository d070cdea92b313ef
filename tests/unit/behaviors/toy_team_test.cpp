// Four robots running the shipped team strategy in a toy kinematic world (no opponents, no
// simulator: walking integrates the request, a shot motion near the ball kicks it along the shot's
// direction). It checks
// the team-level properties asked of the strategy, with and without team messages:
// it scores, and at most two robots are within 50 cm of the ball at least 90% of the time.
// The real figures need the simulator; these are the strategy's own share of them.
#include <gmock/gmock.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string_view>

#include "lua_test_support.hpp"

namespace trot::behaviors {
namespace {

constexpr double kDt = 0.04;
constexpr double kHalfLength = 2700.0;
constexpr double kHalfWidth = 1800.0;

// The shared test host preempts for tens of ms: the clock backstop is not what this tests.
EngineLimits limits() {
  EngineLimits l;
  l.tickWallUs = 10'000'000;
  return l;
}

struct Robot {
  explicit Robot(int player, Rng* rng) : engine(limits(), rng) {
    identity.player = static_cast<std::uint8_t>(player);
    pose.confidence = 0.9F;
    game.state = GamePhaseState::Playing;
    input = {&frame, &pose, &ball, nullptr, &mates, nullptr, &game, &motion, &identity, PlayerRole::None};
  }
  LuaEngine engine;
  FrameInfo frame;
  RobotPose pose;
  BallModel ball;
  TeammateStates mates;
  GameState game;
  MotionInfo motion;
  RobotIdentity identity;
  WorldInput input;
  Requests requests;
  double keyframeLeft = 0.0;
};

struct Result {
  int goals = 0;
  int ownGoals = 0;
  double crowdedFraction = 0.0;  // ticks with more than two robots within 500 mm of the ball
  int errors = 0;
};

// Blue defends the -x goal; red (colour 1) the +x goal, so everything is mirrored through the
// centre spot and the scripts must attack -x.
Result play(bool teamComm, int ticks, std::uint64_t seed, const LoadSpec& spec, std::uint8_t colour = 0) {
  Rng rng(seed);
  std::vector<std::unique_ptr<Robot>> robots;
  const double start[4][2] = {{-2450, 0}, {-1200, 400}, {-600, -600}, {-400, 800}};
  const double attacks = colour == 1 ? -1.0 : 1.0;  // the end of the goal the team attacks
  for (int p = 1; p <= 4; ++p) {
    robots.push_back(std::make_unique<Robot>(p, &rng));
    Robot& r = *robots.back();
    r.game.ourColour = colour;
    r.game.ownGoalSign = colour == 1 ? 1.0F : -1.0F;
    r.pose.pose = {static_cast<float>(attacks * start[p - 1][0]), static_cast<float>(attacks * start[p - 1][1]),
                   attacks > 0.0 ? 0.0F : static_cast<float>(M_PI)};
    EXPECT_TRUE(r.engine.load(spec)) << r.engine.error().text();
  }
  double bx = attacks * 300.0, by = attacks * -200.0, bvx = 0.0, bvy = 0.0;
  Result result;
  int crowded = 0;
  for (int t = 1; t <= ticks; ++t) {
    const auto now = static_cast<hal::TimeNs>(t) * 40'000'000;
    for (auto& rp : robots) {
      Robot& r = *rp;
      r.frame.time = now;
      r.frame.cycle = static_cast<std::uint64_t>(t);
      const double c = std::cos(static_cast<double>(r.pose.pose.theta));
      const double s = std::sin(static_cast<double>(r.pose.pose.theta));
      const double dx = bx - static_cast<double>(r.pose.pose.x);
      const double dy = by - static_cast<double>(r.pose.pose.y);
      const double rx = c * dx + s * dy;
      const double ry = -s * dx + c * dy;
      const bool seen = std::hypot(rx, ry) < 3500.0 && std::fabs(std::atan2(ry, rx)) < 1.6;
      r.ball.seenThisFrame = seen;
      if (seen) {
        r.ball.position = {static_cast<float>(rx), static_cast<float>(ry)};
        r.ball.fieldPosition = {static_cast<float>(bx), static_cast<float>(by)};
        r.ball.velocity = {static_cast<float>((c * bvx + s * bvy) * kDt), static_cast<float>((-s * bvx + c * bvy) * kDt)};
        r.ball.age = 0;
        r.ball.confidence = 1.0F;
      } else {
        r.ball.age += 40'000'000;
      }
      r.mates.mates.clear();
      if (teamComm) {
        for (auto& op : robots) {
          if (op.get() == rp.get()) continue;
          Teammate* m = r.mates.mates.emplace();
          m->player = op->identity.player;
          m->pose = op->pose.pose;
          m->poseConfidence = 0.9F;
          m->role = static_cast<std::uint8_t>(op->requests.team.role);
          m->ballDistanceMm = op->requests.team.modifiedBallDistanceMm;
          m->received = now;
        }
      }
    }
    for (auto& rp : robots) {
      Robot& r = *rp;
      r.input.role = r.requests.team.role;
      const TeamMessageFields keep = r.requests.team;
      if (!r.engine.tick(r.input, r.requests)) {
        ++result.errors;
        ADD_FAILURE() << "player " << int(r.identity.player) << " tick " << t << ": " << r.engine.error().text();
        r.requests.team = keep;
        continue;
      }
      // Motion: walk integrates; a shot within reach kicks the ball where the robot faces.
      const Requests& q = r.requests;
      const double th = static_cast<double>(r.pose.pose.theta);
      if (q.motionSet && q.kind == MotionKind::Walk && r.keyframeLeft <= 0.0) {
        r.pose.pose.x += static_cast<float>((std::cos(th) * q.walk.x - std::sin(th) * q.walk.y) * kDt);
        r.pose.pose.y += static_cast<float>((std::sin(th) * q.walk.x + std::cos(th) * q.walk.y) * kDt);
        r.pose.pose.theta = static_cast<float>(std::remainder(th + static_cast<double>(q.walk.theta) * kDt, 2.0 * M_PI));
        r.motion.kind = MotionKind::Walk;
      } else if (q.motionSet && q.kind == MotionKind::Keyframe) {
        if (r.motion.kind != MotionKind::Keyframe || std::strcmp(r.motion.motion.data(), q.motion.data()) != 0) {
          r.keyframeLeft = 0.8;
          const bool shot = std::strncmp(q.motion.data(), "shot_", 5) == 0;
          const double dx = bx - static_cast<double>(r.pose.pose.x);
          const double dy = by - static_cast<double>(r.pose.pose.y);
          if (shot && std::hypot(dx, dy) < 300.0) {
            // The shot's nominal direction (the motion library's shot_<area>_<direction>).
            const std::string_view name(q.motion.data());
            double direction = 0.0;
            if (name.ends_with("_left_oblique")) direction = M_PI / 4;
            else if (name.ends_with("_right_oblique")) direction = -M_PI / 4;
            else if (name.ends_with("_left")) direction = M_PI / 2;
            else if (name.ends_with("_right")) direction = -M_PI / 2;
            bvx = 1800.0 * std::cos(th + direction);
            bvy = 1800.0 * std::sin(th + direction);
          }
        }
        r.motion.kind = MotionKind::Keyframe;
        r.motion.motion = q.motion;
      } else if (r.keyframeLeft <= 0.0) {
        r.motion.kind = MotionKind::Stand;  // no request (or stand): LuaBehavior writes Stand
      }
      r.keyframeLeft -= kDt;
      r.motion.motionFinished = r.motion.kind != MotionKind::Keyframe || r.keyframeLeft <= 0.0;
      if (r.motion.motionFinished && r.motion.kind == MotionKind::Keyframe) r.motion.kind = MotionKind::Stand;
    }
    // Ball: rolls with friction, bounces off the borders, a goal restarts from the centre.
    bx += bvx * kDt;
    by += bvy * kDt;
    bvx *= 0.97;
    bvy *= 0.97;
    if (std::fabs(bx) > kHalfLength && std::fabs(by) < 400.0) {
      ++(bx * attacks > 0.0 ? result.goals : result.ownGoals);
      bx = 0.0, by = rng.uniform(-600.0, 600.0), bvx = 0.0, bvy = 0.0;
    }
    if (std::fabs(bx) > kHalfLength) bx = std::copysign(kHalfLength, bx), bvx = -bvx * 0.5;
    if (std::fabs(by) > kHalfWidth) by = std::copysign(kHalfWidth, by), bvy = -bvy * 0.5;
    int near = 0;
    for (auto& rp : robots)
      if (std::hypot(static_cast<double>(rp->pose.pose.x) - bx, static_cast<double>(rp->pose.pose.y) - by) < 500.0) ++near;
    if (near > 2) ++crowded;
    if (std::getenv("TOY_DEBUG") && t % 100 == 0) {
      std::cout << "t " << t << " ball " << bx << "," << by << " near " << near;
      for (auto& rp : robots) std::cout << " | " << rp->pose.pose.x << "," << rp->pose.pose.y << " " << rp->engine.running();
      std::cout << "\n";
    }
  }
  result.crowdedFraction = static_cast<double>(crowded) / ticks;
  return result;
}

LoadSpec teamSpec() {
  const std::string lib = testing::libDir();
  return {{lib}, lib + "/main.lua", "team"};
}

TEST(ToyTeam, ScoresAndDoesNotCrowdWithTeamMessages) {
  const Result r = play(true, 4500, 11, teamSpec());  // 3 minutes
  std::cout << "[toy team, messages] goals " << r.goals << ", crowded " << r.crowdedFraction * 100 << "% of ticks\n";
  EXPECT_EQ(r.errors, 0);
  EXPECT_GE(r.goals, 1);
  EXPECT_LE(r.crowdedFraction, 0.10);
}

// The scripts see the field in their team's frame: as red, the same team attacks the -x goal.
TEST(ToyTeam, RedTeamAttacksTheOtherEnd) {
  const Result r = play(true, 4500, 11, teamSpec(), 1);
  std::cout << "[toy team, red] goals " << r.goals << ", own goals " << r.ownGoals << "\n";
  EXPECT_EQ(r.errors, 0);
  EXPECT_GE(r.goals, 1);
  EXPECT_EQ(r.ownGoals, 0);
}

TEST(ToyTeam, ScoresAndDoesNotCollapseWithoutTeamMessages) {
  const Result r = play(false, 4500, 11, teamSpec());
  std::cout << "[toy team, 100% message loss] goals " << r.goals << ", crowded " << r.crowdedFraction * 100 << "% of ticks\n";
  EXPECT_EQ(r.errors, 0);
  EXPECT_GE(r.goals, 1);
  EXPECT_LE(r.crowdedFraction, 0.10);
}

// The measure can fail: a team where everybody chases crowds the ball (about 10% of ticks in
// this toy, which has no collisions and strong kicks; the team strategy stays near 0%).
TEST(ToyTeam, EverybodyChasingCrowdsTheBall) {
  testing::ScriptDir dir;
  dir.write("main.lua", R"(
local ball = require("skills.ball")
local search = require("skills.search")
local field = require("lib.field")
function chase(w)
  if field.ball(w) == nil then return search.searchTurn end
  if ball.canShoot(w) then return ball.shoot end
  return ball.approach
end
)");
  const Result r = play(false, 4500, 11, {{dir.path(), testing::libDir()}, dir.path() + "/main.lua", "chase"});
  std::cout << "[toy team, all chase] goals " << r.goals << ", crowded " << r.crowdedFraction * 100 << "% of ticks\n";
  EXPECT_GT(r.crowdedFraction, 0.05);
}

}  // namespace
}  // namespace trot::behaviors
