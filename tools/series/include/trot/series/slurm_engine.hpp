#pragma once
// Runs the tasks as one Slurm job array, a task an array task. The batch script, the task table,
// the done markers (exit status and times, written by the batch script, so no accounting
// database is needed) and Slurm's own logs go to a fresh folder under sharedDir; the tasks'
// folders and programs must be on a file system that every node mounts too.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "trot/series/engine.hpp"

namespace trot::series {

struct SlurmOptions {
  std::string partition;               // empty: the cluster's default partition
  std::string account;                 // empty: the user's default account
  std::vector<std::string> extraArgs;  // more sbatch options, e.g. --time=10 --mem=2G --qos=...
  std::filesystem::path sharedDir;     // a folder every node mounts (required)
  std::filesystem::path binDir;        // folder of sbatch, squeue, scancel; empty: PATH
  double pollSeconds = 1.0;            // how often the markers and squeue are read
  double timeoutSeconds = 0.0;         // a submission not done by then is cancelled: SeriesError; 0: none

  // The fields from TROT_SLURM_PARTITION, TROT_SLURM_ACCOUNT, TROT_SLURM_SHARED and
  // TROT_SLURM_ARGS (sbatch options separated by spaces); unset ones keep their defaults.
  static SlurmOptions fromEnvironment();
};

class SlurmEngine : public Engine {
 public:
  explicit SlurmEngine(SlurmOptions options);
  const SlurmOptions& options() const { return options_; }
  // The folder of the last run's batch script, task table and markers.
  const std::filesystem::path& arrayDir() const { return arrayDir_; }

 protected:
  void runAttempt(const std::vector<Task>& tasks, const std::vector<std::size_t>& which, int attempt,
                  AttemptSink& sink) override;

 private:
  void prepare(const std::vector<Task>& tasks);
  std::string submit(const std::vector<std::size_t>& which) const;
  bool arrayQueued(const std::string& job) const;

  SlurmOptions options_;
  std::filesystem::path arrayDir_;
};

}  // namespace trot::series
