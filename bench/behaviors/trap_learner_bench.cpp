// The trap learner's cost per 40 ms decision (Jolly Pochie ch. 4.4, the paper's tile coding):
// a greedy decision alone (matches), one learning step (tiles and Q of both actions, epsilon-greedy,
// the Sarsa update) and a whole shared episode replayed by the partner.
#include <benchmark/benchmark.h>

#include <vector>

#include "trot/behaviors/trap_learner.hpp"
#include "trot/util/rng.hpp"

namespace {
using namespace trot::learning;

std::vector<TrapState> states(int n) {
  trot::Rng rng(5);
  std::vector<TrapState> out;
  for (int i = 0; i < n; ++i) out.push_back({rng.uniform(0.0, 2000.0), rng.uniform(-200.0, 200.0), 0.0});
  return out;
}

void BM_TrapGreedyDecision(benchmark::State& state) {
  const TrapLearner learner(TileCoding{}, SarsaParameters{}, 1);
  const auto s = states(1024);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(learner.greedy(s[i++ & 1023]));
}
BENCHMARK(BM_TrapGreedyDecision);

void BM_TrapLearningStep(benchmark::State& state) {
  TrapLearner learner(TileCoding{}, SarsaParameters{}, 1);
  const auto s = states(1024);
  std::size_t i = 0;
  learner.start(s[0]);
  for (auto _ : state) {
    benchmark::DoNotOptimize(learner.step(s[i++ & 1023]));
    if ((i & 255) == 0) {  // keep the episode within its log
      learner.finish(1.0);
      learner.start(s[i & 1023]);
    }
  }
}
BENCHMARK(BM_TrapLearningStep);

void BM_TrapReplay50Steps(benchmark::State& state) {
  TrapLearner own(TileCoding{}, SarsaParameters{}, 1), partner(TileCoding{}, SarsaParameters{}, 2);
  const auto s = states(50);
  own.start(s[0]);
  for (std::size_t i = 1; i < s.size(); ++i) own.step(s[i]);
  own.finish(-1.0);
  for (auto _ : state) partner.replay(own.episode());
}
BENCHMARK(BM_TrapReplay50Steps);

}  // namespace
