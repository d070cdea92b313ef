#include "trap_training.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

namespace trot::tools::trap {
namespace {
using learning::TrapAction;
using learning::TrapLearner;
using sim::TrapOutcome;
using sim::TrapRail;

constexpr int kEpisodeCapFactor = 50;  // two robots: robot 0 learns only after PL holds; cap the rest

struct Setup {
  std::unique_ptr<TrapRail> rail;
  int kicker = 0;
  int episodes[2] = {0, 0};
  double t0 = 0.0;
  int played = 0;
};

struct Run {
  const TrainingOptions& o;
  std::vector<std::unique_ptr<TrapLearner>> learners;
  std::vector<Setup> setups;
  std::vector<EpisodeRecord> records;

  TrapLearner& learner(int setup, int robot) { return *learners[static_cast<std::size_t>(setup * o.robots + robot)]; }
};

learning::TrapState stateOf(const sim::TrapView& v) { return {v.x, v.dx, v.y}; }

// Fig. 4.4 lines 4-41 for one kicked ball.
EpisodeRecord episode(TrapRail& rail, TrapLearner& learner, int receiver) {
  sim::TrapView v = rail.view(receiver);
  TrapAction a = learner.start(stateOf(v));
  EpisodeRecord rec;
  rec.decisions = 1;
  TrapOutcome out = TrapOutcome::None;
  for (;;) {
    rec.x = v.x;
    rec.dx = v.dx;
    rec.y = v.y;
    rec.trueX = v.trueX;
    rec.trueSpeed = v.trueSpeed;
    if (a == TrapAction::Trap) {
      out = rail.trap(receiver);
      break;
    }
    out = rail.ready(receiver);
    if (out != TrapOutcome::None) break;
    v = rail.view(receiver);
    a = learner.step(stateOf(v));
    ++rec.decisions;
  }
  learner.finish(out == TrapOutcome::Held ? 1.0 : -1.0);
  rec.outcome = out;
  return rec;
}

// Every other robot that hears this one learns from its episode (ch. 4.5.3).
void share(Run& run, int setup, int robot, bool group) {
  const TrapLearner& from = run.learner(setup, robot);
  for (int s = 0; s < static_cast<int>(run.setups.size()); ++s) {
    if (s != setup && !group) continue;
    for (int r = 0; r < run.o.robots; ++r)
      if (s != setup || r != robot) run.learner(s, r).replay(from.episode());
  }
}

void playOne(Run& run, int s, int phase, bool sharing) {
  Setup& setup = run.setups[static_cast<std::size_t>(s)];
  TrapRail& rail = *setup.rail;
  rail.kick(setup.kicker);
  const int receiver = rail.partner(setup.kicker);
  EpisodeRecord rec = episode(rail, run.learner(s, receiver), receiver);
  rec.phase = phase;
  rec.setup = s;
  rec.robot = receiver;
  rec.episode = ++setup.episodes[receiver];
  rec.robotTimeS = rail.robotTimeS() - setup.t0;
  run.records.push_back(rec);
  ++setup.played;
  if (sharing) share(run, s, receiver, run.o.group > 1);
  // The passive learner never fetches (ch. 4.5.2): after any miss the active learner does.
  if (rec.outcome == TrapOutcome::Held && run.o.robots == 2) {
    setup.kicker = receiver;
  } else {
    rail.fetch(0);
    setup.kicker = 0;
  }
}

void resetClocks(Run& run) {
  for (Setup& s : run.setups) {
    s.t0 = s.rail->robotTimeS();
    s.episodes[0] = s.episodes[1] = 0;
    s.played = 0;
  }
}

// Plays every set-up in turn until each has reached its episodes or its minutes.
void phase(Run& run, int phaseNo, int episodes, double minutes, bool sharing) {
  for (bool any = true; any;) {
    any = false;
    for (int s = 0; s < static_cast<int>(run.setups.size()); ++s) {
      const Setup& setup = run.setups[static_cast<std::size_t>(s)];
      const bool doneEpisodes =
          episodes > 0 && (setup.episodes[0] >= episodes || setup.played >= kEpisodeCapFactor * episodes);
      const bool doneTime = minutes > 0.0 && setup.rail->robotTimeS() - setup.t0 >= minutes * 60.0;
      if (doneEpisodes || doneTime) continue;
      any = true;
      playOne(run, s, phaseNo, sharing);
    }
  }
}

std::string weightsPath(const TrainingOptions& o, const std::string& what, std::uint64_t seed, int s, int r) {
  return o.weightsDir + "/" + what + "_seed" + std::to_string(seed) + "_setup" + std::to_string(s) + "_robot" +
         std::to_string(r) + ".weights";
}

// Pre-learning alone: each robot trains on a slope of its own. Returns the longest robot time.
double prelearnSolo(Run& run, std::uint64_t seed) {
  double longest = 0.0;
  for (int s = 0; s < static_cast<int>(run.setups.size()); ++s)
    for (int r = 0; r < run.o.robots; ++r) {
      sim::TrapRailOptions solo = run.o.rail;
      solo.robots = 1;
      TrainingOptions soloOptions = run.o;  // one robot and its slope: it fetches after every episode
      soloOptions.robots = 1;
      soloOptions.group = 1;
      Run alone{soloOptions, {}, {}, {}};
      alone.setups.push_back(
          Setup{std::make_unique<TrapRail>(solo, seed * 1000 + 100 + static_cast<std::uint64_t>(s * 2 + r)),
                0,
                {0, 0},
                0.0,
                0});
      alone.learners.push_back(std::move(run.learners[static_cast<std::size_t>(s * run.o.robots + r)]));
      phase(alone, 0, 0, run.o.prelearnMinutes, false);
      for (EpisodeRecord rec : alone.records) {
        rec.setup = s;
        rec.robot = r;
        run.records.push_back(rec);
      }
      run.learners[static_cast<std::size_t>(s * run.o.robots + r)] = std::move(alone.learners.front());
      longest = std::max(longest, alone.setups.front().rail->robotTimeS());
    }
  return longest;
}

void roundTrip(Run& run, std::uint64_t seed, const std::string& what) {
  if (run.o.weightsDir.empty()) return;
  for (int s = 0; s < static_cast<int>(run.setups.size()); ++s)
    for (int r = 0; r < run.o.robots; ++r) {
      const std::string path = weightsPath(run.o, what, seed, s, r);
      run.learner(s, r).saveWeights(path);
      run.learner(s, r).loadWeights(path);
    }
}
}  // namespace

void checkOptions(const TrainingOptions& o) {
  if (o.robots < 1 || o.robots > 2) throw std::invalid_argument("--robots must be 1 or 2");
  if (o.group < 1 || o.group > 64) throw std::invalid_argument("--group must be in [1, 64]");
  if (o.episodes <= 0 && o.minutes <= 0.0) throw std::invalid_argument("give --episodes or --minutes");
  if (o.prelearn != Prelearn::None && o.prelearnMinutes <= 0.0)
    throw std::invalid_argument("--prelearn-minutes must be positive");
  learning::checkTileCoding(o.coding);
  learning::checkSarsaParameters(o.sarsa);
}

TrainingResult train(const TrainingOptions& o, std::uint64_t seed) {
  checkOptions(o);
  const auto wall0 = std::chrono::steady_clock::now();
  Run run{o, {}, {}, {}};
  sim::TrapRailOptions rail = o.rail;
  rail.robots = o.robots;
  for (int s = 0; s < o.group; ++s) {
    run.setups.push_back(
        Setup{std::make_unique<TrapRail>(rail, seed * 1000 + static_cast<std::uint64_t>(s)), 0, {0, 0}, 0.0, 0});
    for (int r = 0; r < o.robots; ++r) {
      run.learners.push_back(
          std::make_unique<TrapLearner>(o.coding, o.sarsa, seed * 1000 + static_cast<std::uint64_t>(s * 2 + r)));
      if (!o.loadWeights.empty()) run.learners.back()->loadWeights(o.loadWeights);
    }
  }
  TrainingResult result;
  result.seed = seed;
  if (o.prelearn == Prelearn::Solo) result.prelearnRobotTimeS = prelearnSolo(run, seed);
  if (o.prelearn == Prelearn::Pair) {
    phase(run, 0, 0, o.prelearnMinutes, false);
    for (const Setup& s : run.setups)
      result.prelearnRobotTimeS = std::max(result.prelearnRobotTimeS, s.rail->robotTimeS());
  }
  if (o.prelearn != Prelearn::None) roundTrip(run, seed, "prelearnt");
  resetClocks(run);
  phase(run, 1, o.episodes, o.minutes, o.share);
  roundTrip(run, seed, "final");
  for (const Setup& s : run.setups) result.robotTimeS = std::max(result.robotTimeS, s.rail->robotTimeS() - s.t0);
  result.episodes = std::move(run.records);
  result.wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

int episodesToRate(const std::vector<EpisodeRecord>& episodes, int robot, double rate, int window) {
  std::vector<int> held;
  for (const EpisodeRecord& e : episodes)
    if (e.phase == 1 && e.setup == 0 && e.robot == robot) held.push_back(e.outcome == TrapOutcome::Held ? 1 : 0);
  int sum = 0;
  for (std::size_t i = 0; i < held.size(); ++i) {
    sum += held[i];
    if (i >= static_cast<std::size_t>(window)) sum -= held[i - static_cast<std::size_t>(window)];
    if (i + 1 >= static_cast<std::size_t>(window) && sum >= rate * window) return static_cast<int>(i + 1);
  }
  return -1;
}

std::vector<double> blockRates(const std::vector<EpisodeRecord>& episodes, int robot, int block) {
  std::vector<double> held, count;
  for (const EpisodeRecord& e : episodes) {
    if (e.phase != 1 || e.robot != robot) continue;
    const auto b = static_cast<std::size_t>((e.episode - 1) / block);
    if (held.size() <= b) {
      held.resize(b + 1, 0.0);
      count.resize(b + 1, 0.0);
    }
    held[b] += e.outcome == TrapOutcome::Held ? 1.0 : 0.0;
    count[b] += 1.0;
  }
  std::vector<double> rates;
  for (std::size_t b = 0; b < held.size(); ++b)
    if (count[b] >= block) rates.push_back(held[b] / count[b]);  // whole blocks only (every set-up)
  return rates;
}

}  // namespace trot::tools::trap
