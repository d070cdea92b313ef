#pragma once
// The files of a Slurm job array: the task table, the batch script that runs line
// $SLURM_ARRAY_TASK_ID of it, and the done markers that script writes.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "trot/series/engine.hpp"

namespace trot::series::slurm {

inline constexpr const char* kTableFile = "tasks.txt";
inline constexpr const char* kScriptFile = "array.sh";
inline constexpr const char* kDoneDir = "done";

// A word the shell reads back as exactly itself.
std::string shellQuote(const std::string& word);

// One line a task: its folder, then its argv, each quoted. Throws SeriesError for a word with
// a newline, which a line-per-task table cannot carry.
std::string taskTable(const std::vector<Task>& tasks);

std::string batchScript(const std::filesystem::path& arrayDir, std::size_t taskCount);

// "0-3", "1,4-6": the tasks of one submission in sbatch --array's syntax.
std::string arraySpec(const std::vector<std::size_t>& which);

std::filesystem::path markerPath(const std::filesystem::path& arrayDir, std::size_t task);
// The outcome in a done marker ("STATUS START END"); nothing while the marker is not there.
std::optional<Outcome> readMarker(const std::filesystem::path& arrayDir, std::size_t task);

}  // namespace trot::series::slurm
