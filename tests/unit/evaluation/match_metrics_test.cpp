// The per-team JSON of a match: goals and own goals from the referee's records, the attack
// ratio, penalties by kind, team messages; and the recorder against a real World and Referee.
#include "trot/evaluation/match_metrics.hpp"

#include <gtest/gtest.h>

#include "track.hpp"
#include "trot/evaluation/recorder.hpp"
#include "trot/sim/referee.hpp"
#include "trot/sim/world.hpp"

namespace trot::evaluation {
namespace {
using testing::Track;

TEST(MatchMetrics, GoalsOwnGoalsAttackRatioPenaltiesAndMessagesPerTeam) {
  Track track;
  track.hold(-1500, 0, 0.1);
  track.kick(0, -2000, 0, 0.5);  // red: a shot on target
  track.hold(-1000, 0, 0.1);
  track.kick(1, -2000, 2000, 0.5);  // red: far wide (1700 mm across), a kick but no shot
  MatchMetrics metrics(Geometry{}, MetricOptions{});
  testing::feed(metrics, track);
  metrics.finish();
  RefereeFacts facts;
  facts.goals = {{0, false}, {0, true}, {1, false}};  // red scores; blue puts one in its own goal
  facts.penalties = {{1, "illegal_position"}, {1, "illegal_position"}, {0, "leaving_the_field"}};
  facts.teamMessages = {std::optional<std::uint64_t>(120), std::nullopt};
  const nlohmann::json j = metrics.json(facts);
  EXPECT_EQ(j["red"]["goals"], 2);
  EXPECT_EQ(j["red"]["own_goals"], 0);
  EXPECT_EQ(j["blue"]["goals"], 1);
  EXPECT_EQ(j["blue"]["own_goals"], 1);
  EXPECT_EQ(j["red"]["kicks"], 2);
  EXPECT_EQ(j["red"]["shots"], 1);
  EXPECT_EQ(j["red"]["shots_on_target"], 1);
  EXPECT_TRUE(j["red"]["attack_ratio"].is_null());  // blue shot never
  EXPECT_DOUBLE_EQ(j["blue"]["attack_ratio"].get<double>(), 0.0);
  EXPECT_EQ(j["blue"]["penalties"]["illegal_position"], 2);
  EXPECT_EQ(j["red"]["penalties"]["leaving_the_field"], 1);
  EXPECT_EQ(j["red"]["team_messages"], 120);
  EXPECT_TRUE(j["blue"]["team_messages"].is_null());
  EXPECT_EQ(j["red"]["ball_bins"].size(), 10u);
  EXPECT_EQ(j["red"]["ball_thirds"].size(), 3u);
  EXPECT_EQ(j["shot_list"].size(), 1u);
  EXPECT_NEAR(j["playing_s"].get<double>(), 1.2, 1e-9);
}

TEST(MatchRecorder, SeesTheRefereesBallOutsAndWhoPutTheBallOut) {
  const FieldModel field = loadField(defaultFieldPath());
  sim::World world(field, sim::WorldOptions{}, 1);
  world.addRobot(sim::Uniform::Red, 1, 2000, 1000, 0);
  sim::Referee referee(world, sim::RefereeOptions{});
  MatchRecorder recorder(world, referee, sim::WorldOptions{}.ballDamping);
  const double dt = 0.005;
  int steps = 0;
  // Up to the kick-off whistle: initial, ready and set take 8 s.
  while (!referee.inPlay() && steps < 4000) {
    world.step(dt);
    referee.step(dt);
    recorder.step(world, referee, dt);
    ++steps;
  }
  ASSERT_TRUE(referee.inPlay());
  world.placeBall(0, 1700);
  world.setBallVelocity(0, 1500);  // nobody touched it: out over the +y side line
  for (int n = 0; n < 400 && referee.ballOuts() == 0; ++n) {
    world.step(dt);
    referee.step(dt);
    recorder.step(world, referee, dt);
  }
  ASSERT_EQ(referee.ballOuts(), 1);
  const nlohmann::json j = recorder.finish(referee);
  ASSERT_EQ(j["ball_out_list"].size(), 1u);
  EXPECT_EQ(j["ball_out_list"][0]["team"], "nobody");
  EXPECT_EQ(j["ball_out_list"][0]["line"], "side_line");
  EXPECT_NEAR(j["ball_out_list"][0]["y"].get<double>(), 1800.0 + field.ballDiameter / 2.0, 30.0);
  EXPECT_EQ(j["ball_outs_by_nobody"], 1);
  EXPECT_GT(j["playing_s"].get<double>(), 0.0);
}

}  // namespace
}  // namespace trot::evaluation
