#pragma once
// A series is a list of independent tasks: each a command line with a folder of its own. An engine
// runs them (on this machine or on a cluster) and gives back one result a task.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace trot::series {

// A task runs with its folder as working directory, stdin from /dev/null and its output in
// kStdoutFile / kStderrFile there. Its program is looked up on PATH when argv[0] has no '/', and
// otherwise taken relative to the caller's working directory; the other arguments are passed as
// they are, so relative paths in them resolve from the task's folder.
struct Task {
  std::vector<std::string> argv;
  std::filesystem::path dir;
};

inline constexpr const char* kStdoutFile = "stdout.log";
inline constexpr const char* kStderrFile = "stderr.log";
// A retried task's first attempt keeps its output under these names.
inline constexpr const char* kFirstStdoutFile = "stdout.1.log";
inline constexpr const char* kFirstStderrFile = "stderr.1.log";

// The exit status as a shell gives it: the program's exit code, 128 + N when signal N ended it,
// kNoStatus when it never ran or its end was not seen (failure says why).
inline constexpr int kNoStatus = -1;

struct TaskResult {
  std::filesystem::path dir;
  int exitStatus = kNoStatus;
  int attempts = 0;
  double wallSeconds = 0.0;  // of the last attempt
  std::string failure;       // empty when the task succeeded
  bool ok() const { return failure.empty(); }
};

struct Progress {
  std::size_t done = 0;  // tasks with a final result (succeeded, or failed on every attempt)
  std::size_t failed = 0;
  std::size_t total = 0;
  double elapsedSeconds = 0.0;
  double remainingSeconds = -1.0;  // estimate from the pace so far; negative while unknown
};

// What a caller hears while a series runs: progress after every finished task (and about once
// a second in between, so a clock can move), and notices such as tasks that are being retried.
struct Observer {
  std::function<void(const Progress&)> progress;
  std::function<void(const std::string&)> notice;
};

// Refused set-ups and engine failures: a program that is missing, a submission refused, a task
// the engine cannot express. A task that fails is not an error but a result.
class SeriesError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace trot::series
