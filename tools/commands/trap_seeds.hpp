#pragma once
// The seeds of `trot experiment trap` as tasks of the series engine (tools/series): one
// `trot experiment trap --seeds 1` process per seed, on this machine (--engine local) or as one
// Slurm job array (--engine slurm), each in OUT/seeds/NNN; their episodes.csv and summary.json
// are read back into the results the figures are drawn from.
#include <filesystem>
#include <string>
#include <vector>

#include "series_run.hpp"
#include "trap_training.hpp"

namespace trot::tools::trap {

// One seed's command line after `trot experiment trap` (--seed, --seeds 1, --jobs 1, --out dir
// are added per seed).
using SeedArguments = std::vector<std::string>;

// Runs seeds seed .. seed + count - 1; throws std::runtime_error naming the failed seeds' folders.
std::vector<TrainingResult> runSeedTasks(const SeedArguments& arguments, std::uint64_t seed, int count,
                                         const EngineChoice& engine, const std::filesystem::path& out);

// One seed's episodes back from its episodes.csv (the experiment writes every field it needs);
// throws std::runtime_error naming file:line on a malformed row.
std::vector<EpisodeRecord> readEpisodes(const std::filesystem::path& csv);

}  // namespace trot::tools::trap
