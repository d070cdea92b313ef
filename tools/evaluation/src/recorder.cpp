#include "trot/evaluation/recorder.hpp"

#include "trot/evaluation/referee_view.hpp"

namespace trot::evaluation {
namespace {
int teamIndex(sim::Uniform team) { return team == sim::Uniform::Red ? 0 : 1; }

MetricOptions withDamping(MetricOptions options, double damping) {
  options.kicks.ballDampingPerS = damping;
  return options;
}
}  // namespace

MatchRecorder::MatchRecorder(const sim::World& world, const sim::Referee& referee, double ballDampingPerS,
                             MetricOptions options)
    : metrics_(Geometry::of(world.field()), withDamping(options, ballDampingPerS)),
      ballOuts_(referee.ballOuts()),
      goals_(referee.goals().size()) {
  for (int i = 0; i < world.robotCount() && i < kMaxRobots; ++i)
    kicks_[static_cast<std::size_t>(i)] = world.robot(i).kicks;
}

void MatchRecorder::step(const sim::World& world, const sim::Referee& referee, double dt) {
  Frame& f = frame_;
  f.t = world.time();
  f.dt = dt;
  f.matchTime = referee.matchTime();
  f.playing = referee.inPlay();
  f.ballX = world.ballX();
  f.ballY = world.ballY();
  f.lastTouch = world.lastTouch();
  f.kicked = 0;
  f.robotCount = std::min(world.robotCount(), kMaxRobots);
  for (int i = 0; i < f.robotCount; ++i) {
    const sim::SimRobot& r = world.robot(i);
    f.robots[static_cast<std::size_t>(i)] = {teamIndex(r.team), r.player, r.x, r.y, !r.removed};
    int& kicks = kicks_[static_cast<std::size_t>(i)];
    if (r.kicks != kicks) f.kicked |= 1U << i;
    kicks = r.kicks;
  }
  f.ballOut = referee.ballOuts() != ballOuts_;
  ballOuts_ = referee.ballOuts();
  f.goal = referee.goals().size() != goals_;
  goals_ = referee.goals().size();
  // A goal ends the Playing state in the same step; the step still was play.
  if (f.goal) f.playing = true;
  f.ownGoalSign = {ownGoalSign(referee, sim::Uniform::Red), ownGoalSign(referee, sim::Uniform::Blue)};
  metrics_.add(f);
}

nlohmann::json MatchRecorder::finish(const sim::Referee& referee) {
  metrics_.finish();
  return metrics_.json(refereeFacts(referee));
}

RefereeFacts refereeFacts(const sim::Referee& referee) {
  RefereeFacts facts;
  for (const sim::GoalRecord& g : referee.goals()) facts.goals.push_back({teamIndex(g.team), g.ownGoal});
  for (const sim::PenaltyRecord& p : referee.penalties())
    facts.penalties.push_back(
        {teamIndex(p.team), std::string(protocol::gc::penaltyName(static_cast<std::uint8_t>(p.penalty)))});
  for (sim::Uniform team : {sim::Uniform::Red, sim::Uniform::Blue})
    facts.teamMessages[static_cast<std::size_t>(teamIndex(team))] = teamMessages(referee, team);
  return facts;
}

}  // namespace trot::evaluation
