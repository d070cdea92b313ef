#include "trot/series/slurm_engine.hpp"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>
#include <thread>
#include <utility>

#include "process.hpp"
#include "slurm_files.hpp"

namespace trot::series {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// squeue failing this many times in a row (the controller gone) ends the wait.
constexpr int kSqueueFailuresAllowed = 30;
// How long markers may take to appear after the array left the queue (a network file system
// shows another node's new file late).
constexpr double kMarkerGraceSeconds = 30.0;

std::string envOr(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? value : fallback;
}

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

fs::path slurmCommand(const std::string& name, const fs::path& binDir) {
  fs::path program = findProgram(name, binDir);
  if (program.empty()) {
    throw SeriesError(
        name + " not found " + (binDir.empty() ? "on PATH" : "in " + binDir.string()) +
        ": install Slurm's client commands (slurm-client; toolchain/install-deps.sh) or name their folder "
        "(SlurmOptions::binDir, TROT_SLURM_BIN)");
  }
  return program;
}

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out.flush()) throw SeriesError("cannot write " + path.string());
}

fs::path freshFolder(const fs::path& parent) {
  std::error_code error;
  fs::create_directories(parent, error);
  if (error) throw SeriesError("cannot make the shared folder " + parent.string() + ": " + error.message());
  for (int n = 1;; ++n) {
    const fs::path candidate = parent / ("slurm-array-" + std::to_string(n));
    if (fs::create_directory(candidate, error)) return candidate;
    if (error) throw SeriesError("cannot make " + candidate.string() + ": " + error.message());
  }
}

enum class Queue { Queued, Gone, Unknown };

// Cancels the array when the wait ends early (a time-out, an observer that threw).
class CancelGuard {
 public:
  CancelGuard(fs::path scancel, std::string job) : scancel_(std::move(scancel)), job_(std::move(job)) {}
  ~CancelGuard() {
    if (armed_) {
      try {
        capture({scancel_.string(), job_});
      } catch (const SeriesError&) {
        // Nothing more to do: the array is left to Slurm.
      }
    }
  }
  CancelGuard(const CancelGuard&) = delete;
  CancelGuard& operator=(const CancelGuard&) = delete;
  void disarm() { armed_ = false; }

 private:
  fs::path scancel_;
  std::string job_;
  bool armed_ = true;
};

}  // namespace

SlurmOptions SlurmOptions::fromEnvironment() {
  SlurmOptions options;
  options.partition = envOr("TROT_SLURM_PARTITION", options.partition);
  options.account = envOr("TROT_SLURM_ACCOUNT", options.account);
  options.sharedDir = envOr("TROT_SLURM_SHARED", options.sharedDir.string());
  options.binDir = envOr("TROT_SLURM_BIN", options.binDir.string());
  std::istringstream args(envOr("TROT_SLURM_ARGS", ""));
  for (std::string arg; args >> arg;) options.extraArgs.push_back(arg);
  return options;
}

SlurmEngine::SlurmEngine(SlurmOptions options) : options_(std::move(options)) {
  if (options_.pollSeconds <= 0.0) throw SeriesError("slurm engine: pollSeconds must be positive");
}

void SlurmEngine::prepare(const std::vector<Task>& tasks) {
  if (options_.sharedDir.empty()) {
    throw SeriesError(
        "slurm engine: no shared folder: name one that every node mounts (SlurmOptions::sharedDir, "
        "TROT_SLURM_SHARED)");
  }
  slurmCommand("sbatch", options_.binDir);
  const std::string table = slurm::taskTable(tasks);
  arrayDir_ = freshFolder(fs::absolute(options_.sharedDir).lexically_normal());
  fs::create_directory(arrayDir_ / slurm::kDoneDir);
  writeFile(arrayDir_ / slurm::kTableFile, table);
  writeFile(arrayDir_ / slurm::kScriptFile, slurm::batchScript(arrayDir_, tasks.size()));
}

std::string SlurmEngine::submit(const std::vector<std::size_t>& which) const {
  std::vector<std::string> argv{slurmCommand("sbatch", options_.binDir).string(), "--parsable",
                                "--array=" + slurm::arraySpec(which)};
  if (!options_.partition.empty()) argv.push_back("--partition=" + options_.partition);
  if (!options_.account.empty()) argv.push_back("--account=" + options_.account);
  argv.insert(argv.end(), options_.extraArgs.begin(), options_.extraArgs.end());
  argv.push_back((arrayDir_ / slurm::kScriptFile).string());
  const Captured result = capture(argv);
  if (result.exitStatus != 0) {
    throw SeriesError("sbatch refused the job array (" + describeStatus(result.exitStatus) +
                      "): " + trimmed(result.err + result.out));
  }
  // --parsable prints "JOBID" or "JOBID;CLUSTER".
  const std::string job = trimmed(result.out.substr(0, result.out.find(';')));
  if (job.empty() || job.find_first_not_of("0123456789") != std::string::npos) {
    throw SeriesError("sbatch answered '" + trimmed(result.out) + "', not a job id");
  }
  return job;
}

namespace {

Queue queueState(const fs::path& squeue, const std::string& job, std::string& error) {
  const Captured result = capture({squeue.string(), "--noheader", "--array", "--jobs=" + job, "--format=%i"});
  if (result.exitStatus == 0) return trimmed(result.out).empty() ? Queue::Gone : Queue::Queued;
  // A job the controller has already forgotten is over.
  if (result.err.find("Invalid job id") != std::string::npos) return Queue::Gone;
  error = trimmed(result.err);
  return Queue::Unknown;
}

}  // namespace

void SlurmEngine::runAttempt(const std::vector<Task>& tasks, const std::vector<std::size_t>& which, int attempt,
                             AttemptSink& sink) {
  if (attempt == 1) prepare(tasks);
  for (std::size_t task : which) {
    std::error_code ignored;
    fs::remove(slurm::markerPath(arrayDir_, task), ignored);
  }
  const fs::path squeue = slurmCommand("squeue", options_.binDir);
  const std::string job = submit(which);
  CancelGuard guard(slurmCommand("scancel", options_.binDir), job);
  sink.notice("slurm: job array " + job + " submitted (" + std::to_string(which.size()) + " tasks, files in " +
              arrayDir_.string() + ")");
  std::vector<std::size_t> pending = which;
  const Clock::time_point start = Clock::now();
  std::optional<Clock::time_point> goneSince;
  int squeueFailures = 0;
  while (true) {
    std::vector<std::size_t> still;
    for (std::size_t task : pending) {
      if (auto outcome = slurm::readMarker(arrayDir_, task)) {
        sink.finished(task, *outcome);
      } else {
        still.push_back(task);
      }
    }
    pending.swap(still);
    if (pending.empty()) break;
    const double waited = std::chrono::duration<double>(Clock::now() - start).count();
    if (goneSince) {
      if (std::chrono::duration<double>(Clock::now() - *goneSince).count() >= kMarkerGraceSeconds) break;
    } else {
      std::string error;
      const Queue state = queueState(squeue, job, error);
      squeueFailures = state == Queue::Unknown ? squeueFailures + 1 : 0;
      if (squeueFailures >= kSqueueFailuresAllowed)
        throw SeriesError("squeue keeps failing for job " + job + ": " + error);
      if (state == Queue::Gone) goneSince = Clock::now();
      if (options_.timeoutSeconds > 0.0 && waited > options_.timeoutSeconds) {
        std::ostringstream text;
        text << "slurm: job array " << job << " not done after " << options_.timeoutSeconds << " s; cancelled";
        throw SeriesError(text.str());
      }
    }
    sink.tick();
    std::this_thread::sleep_for(std::chrono::duration<double>(options_.pollSeconds));
  }
  guard.disarm();
  for (std::size_t task : pending) {
    sink.finished(task,
                  Outcome{kNoStatus, 0.0,
                          "no result: its array task ended without a done marker (Slurm's log: " +
                              (arrayDir_ / ("slurm-" + job + "_" + std::to_string(task) + ".out")).string() + ")"});
  }
}

}  // namespace trot::series
