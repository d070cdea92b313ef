// The match speed (the root README's figure): a whole 4-vs-4 `trot match`, all 8 robots running the
// whole firmware with vision, timed as a process, as a user runs it. The real-time factor
// (simulated seconds per wall-clock second) and the per-stage thread time come from the match's
// own timing.json. Slow by nature: one iteration per repetition.
//
//   build/host/bin/trot_bench_match --benchmark_filter='BM_Match/10' --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

void BM_Match(benchmark::State& state) {
  const auto minutes = state.range(0);
  const auto out = std::filesystem::temp_directory_path() / ("trot_bench_match_" + std::to_string(minutes));
  const std::string command = std::string(TROT_BIN_DIR) + "/trot match --seed 1 --minutes " + std::to_string(minutes) +
                              " --out " + out.string() + " > /dev/null 2>&1";
  nlohmann::json timing;
  for (auto _ : state) {
    if (std::system(command.c_str()) != 0) {
      state.SkipWithError(("failed: " + command).c_str());
      return;
    }
    std::ifstream in(out / "timing.json");
    timing = nlohmann::json::parse(in);
  }
  state.counters["realtime_factor"] = timing.at("realtime_factor").get<double>();
  state.counters["sim_s"] = timing.at("sim_s").get<double>();
  state.counters["render_thread_s"] = timing.at("stages_s").at("of_which_render").get<double>();
  state.counters["cognition_thread_s"] = timing.at("stages_s").at("firmware_cognition").get<double>();
  state.counters["motion_thread_s"] = timing.at("stages_s").at("firmware_motion").get<double>();
}
// 1 minute for a quick look; 10 minutes is the README's figure (about a minute of wall time).
BENCHMARK(BM_Match)->Arg(1)->Arg(10)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
