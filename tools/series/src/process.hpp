#pragma once
// Child processes for the engines: a task with its output in files, and a short command (sbatch,
// squeue) whose output is read back.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

#include "trot/series/task.hpp"

namespace trot::series {

// Starts task (argv already checked) in its folder. On failure returns -1 with error set.
pid_t spawnTask(const Task& task, std::string& error);

// The shell's form of a waitpid() status: the exit code, or 128 + the signal.
int shellStatus(int waitStatus);
// "exit 3", "killed by signal 9 (Killed)", "" for 0.
std::string describeStatus(int exitStatus);

struct Captured {
  int exitStatus = kNoStatus;
  std::string out;
  std::string err;
};
// Runs argv to its end with stdin from /dev/null. Throws SeriesError when it cannot start.
Captured capture(const std::vector<std::string>& argv);

// name in binDir, or on PATH when binDir is empty; empty when it is not there.
std::filesystem::path findProgram(const std::string& name, const std::filesystem::path& binDir);

}  // namespace trot::series
