// Referee rules: the game's states, goals, ball out, penalties, and real GameController bytes.
#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <string>

#include "trot/sim/referee.hpp"

using namespace trot;
using namespace trot::sim;
namespace gc = trot::protocol::gc;

namespace {
constexpr double kDt = 0.005;
struct Game {
  World world{loadField(defaultFieldPath()), WorldOptions{}, 1};
  std::unique_ptr<Referee> referee;
  explicit Game(double halfSeconds = 10.0) {
    for (Uniform t : {Uniform::Red, Uniform::Blue})
      for (int p = 1; p <= 4; ++p) world.addRobot(t, p, 0, 0, 0);
    RefereeOptions o;
    o.halfSeconds = halfSeconds;
    referee = std::make_unique<Referee>(world, o);
  }
  void run(double seconds) {
    for (int i = 0; i < static_cast<int>(seconds / kDt + 0.5); ++i) {
      world.step(kDt);
      referee->step(kDt);
    }
  }
  // Until the ball is in play: the referee's whistle (the packets say Set for 15 s more).
  void untilPlaying() {
    for (int i = 0; i < 10000 && !referee->inPlay(); ++i) run(kDt);
  }
};
}  // namespace

TEST(Referee, RunsInitialReadySetPlayingTwoHalvesFinished) {
  Game g(3.0);
  EXPECT_EQ(g.referee->state(), gc::State::Initial);
  g.run(1.5);
  EXPECT_EQ(g.referee->state(), gc::State::Ready);
  g.run(5.0);
  EXPECT_EQ(g.referee->state(), gc::State::Set);
  g.untilPlaying();
  EXPECT_TRUE(g.referee->firstHalf());
  g.run(3.1);
  EXPECT_FALSE(g.referee->firstHalf());
  EXPECT_NE(g.referee->state(), gc::State::Playing);
  g.untilPlaying();
  g.run(3.1);
  EXPECT_TRUE(g.referee->finished());
  EXPECT_NEAR(g.referee->matchTime(), 6.0, 0.05);
}

TEST(Referee, KickOffPlacesTeamsInTheirHalves) {
  Game g;
  g.untilPlaying();
  for (int i = 0; i < g.world.robotCount(); ++i) {
    const auto& r = g.world.robot(i);
    // Blue defends the sky-blue goal at -x, red the yellow goal at +x; each faces the goal it attacks.
    if (r.team == Uniform::Red) EXPECT_GT(r.x, 0.0);
    else EXPECT_LT(r.x, 0.0);
    EXPECT_NEAR(std::cos(r.theta), r.team == Uniform::Red ? -1.0 : 1.0, 1e-9);
  }
  EXPECT_NEAR(g.world.ballX(), 0.0, 1e-6);
}

TEST(Referee, PlacesRobotsAtTheKickoffFileSlotsInTheTeamFrame) {
  // A plan of its own: the referee reads the file it is given, and turns each slot to the team's side.
  const std::string path = ::testing::TempDir() + "/referee_kickoff.yaml";
  {
    std::ofstream out(path);
    out << "format: trot-kickoff\nversion: 1\nslots:\n"
           "  - {player: 1, x: -2400, y: 100, theta: 0}\n  - {player: 2, x: -1500, y: 700, theta: 0.5}\n"
           "  - {player: 3, x: -900, y: -600, theta: 0}\n  - {player: 4, x: -600, y: 300, theta: 0}\n"
           "kicking:\n  - {player: 4, x: -250, y: -20, theta: 0}\n";
  }
  World world{loadField(defaultFieldPath()), WorldOptions{}, 1};
  for (Uniform t : {Uniform::Red, Uniform::Blue})
    for (int p = 1; p <= 4; ++p) world.addRobot(t, p, 0, 0, 0);
  RefereeOptions o;
  o.kickoffPath = path;
  Referee referee(world, o);
  for (int i = 0; i < world.robotCount(); ++i) {
    const auto& r = world.robot(i);
    const Pose2 slot = referee.kickoffPlan().slot(r.player, r.team == Uniform::Red);  // red kicks off first
    const double own = referee.ownGoalSign(r.team);
    EXPECT_NEAR(r.x, -own * slot.x, 1e-3) << i;
    EXPECT_NEAR(r.y, -own * slot.y, 1e-3) << i;
    EXPECT_NEAR(std::cos(r.theta - slot.theta), -own, 1e-6) << i;  // red turned by pi
  }
  const auto& redFour = world.robot(3);
  ASSERT_EQ(redFour.player, 4);
  EXPECT_NEAR(redFour.x, 250.0, 1e-3);  // the kicking slot
  EXPECT_NEAR(redFour.y, 20.0, 1e-3);
  EXPECT_NEAR(world.robot(7).x, -600.0, 1e-3);  // blue's player 4: the ordinary slot
  // A plan that breaks the rules is refused with the file and line.
  {
    std::ofstream out(path);
    out << "format: trot-kickoff\nversion: 1\nslots:\n  - {player: 1, x: 2400, y: 0, theta: 0}\n";
  }
  try {
    Referee bad(world, o);
    ADD_FAILURE() << "a slot in the other half was accepted";
  } catch (const KickoffError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":4: key 'slots[0].x'"), std::string::npos) << e.what();
  }
}

TEST(Referee, GoalScoresAndRestartsWithKickOffForTheOtherTeam) {
  Game g;
  g.untilPlaying();
  g.world.placeBall(-2800.0, 0.0);  // into the sky-blue goal, blue's: red scores
  g.run(kDt);
  EXPECT_EQ(g.referee->score(Uniform::Red), 1);
  EXPECT_EQ(g.referee->score(Uniform::Blue), 0);
  ASSERT_EQ(g.referee->goals().size(), 1U);
  EXPECT_EQ(g.referee->goals()[0].team, Uniform::Red);
  EXPECT_EQ(g.referee->state(), gc::State::Ready);
  EXPECT_NEAR(g.world.ballX(), 0.0, 1e-6);
  gc::Data data;
  g.run(0.6);
  ASSERT_TRUE(gc::parse(g.referee->packet().data(), g.referee->packet().size(), data).ok());
  EXPECT_EQ(data.kickingTeam, g.referee->teamNumber(Uniform::Blue));
  EXPECT_EQ(data.teams[g.referee->indexOf(Uniform::Red)].score, 1);
}

TEST(Referee, BallOutIsPlacedBackOnTheField) {
  Game g;
  g.untilPlaying();
  g.world.placeBall(500.0, 1900.0);
  g.run(kDt);
  EXPECT_EQ(g.referee->ballOuts(), 1);
  EXPECT_LT(std::abs(g.world.ballY()), 1800.0 - 300.0);
  EXPECT_TRUE(g.referee->inPlay());
}

TEST(Referee, IllegalDefenderAndLeavingTheFieldArePenalisedForPenaltyTime) {
  Game g(100.0);
  g.untilPlaying();
  // Red player 2 (not the goalie) stands in red's own goal box (at +x).
  g.world.placeRobot(1, 2500.0, 0.0, 0.0);
  g.run(1.2);
  ASSERT_EQ(g.referee->penalties().size(), 1U);
  EXPECT_EQ(g.referee->penalties()[0].penalty, gc::Penalty::IllegalPosition);
  EXPECT_TRUE(g.world.robot(1).removed);
  gc::Data data;
  g.run(0.5);
  ASSERT_TRUE(gc::parse(g.referee->packet().data(), g.referee->packet().size(), data).ok());
  const auto& red = data.teams[g.referee->indexOf(Uniform::Red)];
  EXPECT_EQ(red.players[1].penalty, static_cast<int>(gc::Penalty::IllegalPosition));
  EXPECT_GT(red.players[1].secsTillUnpenalised, 25);
  // The goalie may stand there.
  g.world.placeRobot(0, 2500.0, 100.0, 0.0);
  g.world.placeRobot(5, 1000.0, 2000.0, 0.0);  // blue 2 walks off the field
  g.run(1.2);
  ASSERT_EQ(g.referee->penalties().size(), 2U);
  EXPECT_EQ(g.referee->penalties()[1].penalty, gc::Penalty::LeavingTheField);
  g.run(29.0);
  EXPECT_FALSE(g.world.robot(1).removed);
  EXPECT_GT(g.world.robot(1).x, 0.0);  // back in its own half
}

TEST(Referee, TheWhistleEndsSetWhileThePacketsSaySetFor15SecondsMore) {
  Game g(100.0);
  for (int i = 0; i < 10000 && g.referee->state() != gc::State::Set; ++i) g.run(kDt);
  g.untilPlaying();
  ASSERT_EQ(g.referee->whistles().size(), 1U);
  ASSERT_EQ(g.world.sound().whistles().size() >= 1, true);
  EXPECT_DOUBLE_EQ(g.world.sound().whistles().back().start, g.referee->whistles().back());
  gc::Data data;
  g.run(14.0);
  ASSERT_TRUE(gc::parse(g.referee->packet().data(), g.referee->packet().size(), data).ok());
  EXPECT_EQ(data.state, gc::State::Set);
  EXPECT_EQ(data.secondaryTime, 0);
  EXPECT_LE(data.secsRemaining, 87);  // the clock runs from the whistle, as the real GameController's
  g.run(1.5);
  ASSERT_TRUE(gc::parse(g.referee->packet().data(), g.referee->packet().size(), data).ok());
  EXPECT_EQ(data.state, gc::State::Playing);
}

TEST(Referee, AtHalfTimeTheTeamsChangeEndsAndThePacketListsThemTheOtherWayRound) {
  Game g(3.0);
  gc::Data first, second;
  g.run(1.5);
  ASSERT_TRUE(gc::parse(g.referee->packet().data(), g.referee->packet().size(), first).ok());
  EXPECT_EQ(g.referee->ownGoalSign(Uniform::Blue), -1.0);
  g.untilPlaying();
  g.run(3.5);  // the half ends
  ASSERT_FALSE(g.referee->firstHalf());
  g.run(0.6);
  ASSERT_TRUE(gc::parse(g.referee->packet().data(), g.referee->packet().size(), second).ok());
  EXPECT_EQ(second.teams[0].teamNumber, first.teams[1].teamNumber);
  EXPECT_EQ(second.teams[1].teamNumber, first.teams[0].teamNumber);
  EXPECT_EQ(second.teams[0].fieldPlayerColour, first.teams[1].fieldPlayerColour);  // colours kept
  EXPECT_EQ(g.referee->ownGoalSign(Uniform::Blue), 1.0);
  EXPECT_EQ(g.referee->ownGoalSign(Uniform::Red), -1.0);
  // The team listed first defends the same goal in both halves.
  EXPECT_EQ(g.referee->ownGoalSign(g.referee->indexOf(Uniform::Red) == 0 ? Uniform::Red : Uniform::Blue),
            Referee::kFirstListedOwnGoalSign);
  for (int i = 0; i < 10000 && g.referee->state() != gc::State::Set; ++i) g.run(kDt);
  for (int i = 0; i < g.world.robotCount(); ++i) {
    const auto& r = g.world.robot(i);
    if (r.team == Uniform::Red)
      EXPECT_LT(r.x, 0.0) << i;  // red now at the -x end
    else
      EXPECT_GT(r.x, 0.0) << i;
  }
}

TEST(Referee, MovingInSetBeforeTheWhistleIsPenalisedAsIllegalMotion) {
  Game g(100.0);
  for (int i = 0; i < 10000 && g.referee->state() != gc::State::Set; ++i) g.run(kDt);
  g.run(0.7);
  ASSERT_FALSE(g.referee->inPlay());
  const SimRobot& blue3 = g.world.robot(6);
  g.world.placeRobot(6, blue3.x + 300.0, blue3.y, blue3.theta);  // a false start
  g.run(kDt);
  ASSERT_EQ(g.referee->penalties().size(), 1U);
  EXPECT_EQ(g.referee->penalties()[0].penalty, gc::Penalty::IllegalMotionInSet);
  EXPECT_EQ(g.referee->penalties()[0].team, Uniform::Blue);
  EXPECT_TRUE(g.world.robot(6).removed);
}

TEST(Referee, TeamMessagesCountAgainstTheBudgetAndOverspendingTakesTheGoalsAway) {
  Game g(100.0);
  for (int i = 0; i < 10; ++i) g.referee->countTeamMessage(Uniform::Red);  // initial: not counted
  EXPECT_EQ(g.referee->teamMessages(Uniform::Red), 0U);
  g.untilPlaying();
  g.world.placeBall(-2800.0, 0.0);  // red scores
  g.run(kDt);
  ASSERT_EQ(g.referee->score(Uniform::Red), 1);
  for (int i = 0; i < 1200; ++i) g.referee->countTeamMessage(Uniform::Red);
  EXPECT_EQ(g.referee->messageBudget(Uniform::Red), 0);
  EXPECT_EQ(g.referee->score(Uniform::Red), 1);  // the budget spent, not exceeded
  g.referee->countTeamMessage(Uniform::Red);
  EXPECT_TRUE(g.referee->overBudget(Uniform::Red));
  EXPECT_EQ(g.referee->score(Uniform::Red), 0);
  EXPECT_EQ(g.referee->messageBudget(Uniform::Blue), 1200);
}
