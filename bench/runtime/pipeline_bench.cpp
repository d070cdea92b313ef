// Cost of the runtime itself, without real perception: the empty pipeline, the per-stage
// timing overhead against calling the same modules directly, and whole lockstep cycles.
#include <benchmark/benchmark.h>

#include <ctime>

#include "trot/firmware/config_schema.hpp"
#include "trot/firmware/runtime.hpp"
#include "trot/framework/pipeline.hpp"
#include "trot/hal/backends.hpp"
#include "trot/sim/register.hpp"

namespace {
struct Counter {
  TROT_REPRESENTATION(BenchCounter);
  std::uint64_t value = 0;
};

class Increment final : public trot::Module {
 public:
  explicit Increment(int index) : name_("Increment" + std::to_string(index)) {}
  std::string_view name() const override { return name_; }
  void declare(trot::Declarations& d) const override { d.reads<Counter>(); }
  void run(const trot::ModuleContext& context) override { benchmark::DoNotOptimize(context.read<Counter>().value); }

 private:
  std::string name_;
};

class MonotonicClock final : public trot::hal::Clock {
 public:
  trot::hal::TimeNs now() const override { return costNow(); }
  trot::hal::TimeNs costNow() const override {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1'000'000'000LL + ts.tv_nsec;
  }
};

trot::Pipeline makePipeline(int modules) {
  std::vector<trot::ModuleEntry> entries;
  for (int i = 0; i < modules; ++i) entries.push_back({std::make_unique<Increment>(i), 0});
  trot::Declarations inputs;
  inputs.writes<Counter>();
  trot::Pipeline pipeline("bench", std::move(entries), inputs, 40'000'000);
  pipeline.start();
  return pipeline;
}

void BM_PipelineRun(benchmark::State& state) {
  auto pipeline = makePipeline(static_cast<int>(state.range(0)));
  MonotonicClock clock;
  for (auto _ : state) pipeline.run(clock.costNow(), clock);
  state.SetLabel(std::to_string(state.range(0)) + " no-op modules, timed");
}
BENCHMARK(BM_PipelineRun)->Arg(0)->Arg(10);

// Baseline: the same ten modules called directly, no timing, no budget bookkeeping.
void BM_DirectCalls(benchmark::State& state) {
  std::vector<std::unique_ptr<trot::Module>> modules;
  trot::Blackboard blackboard;
  blackboard.add<Counter>();
  trot::Declarations declarations;
  declarations.reads<Counter>();
  for (int i = 0; i < 10; ++i) modules.push_back(std::make_unique<Increment>(i));
  std::vector<trot::ModuleContext> contexts;
  for (auto& m : modules) contexts.emplace_back(blackboard, declarations, m->name());
  for (auto _ : state)
    for (std::size_t i = 0; i < modules.size(); ++i) modules[i]->run(contexts[i]);
  state.SetLabel("10 no-op modules, direct");
}
BENCHMARK(BM_DirectCalls);

// One cognition cycle plus its eight motion cycles of the real firmware over a backend, log off.
void BM_LockstepFrame(benchmark::State& state, const char* backendKind) {
  trot::sim::registerBackends();
  const auto schema = trot::firmware::makeConfigSchema();
  trot::Config config(schema);
  trot::hal::BackendOptions options;
  options.kind = backendKind;
  options.lockstep = true;
  std::string error;
  auto backend = trot::hal::makeBackend(options, error);
  trot::firmware::Runtime runtime(config, *backend, {});
  std::uint64_t target = 0;
  for (auto _ : state) runtime.runLockstep(++target);
  state.SetLabel(std::string(backendKind) + " backend: 1 cognition + 8 motion cycles");
}
BENCHMARK_CAPTURE(BM_LockstepFrame, null, "null");
BENCHMARK_CAPTURE(BM_LockstepFrame, sim, "sim");
}  // namespace

BENCHMARK_MAIN();
