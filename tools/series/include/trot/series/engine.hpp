#pragma once
// The part every engine shares: checking the tasks, the second attempt of each failed task,
// progress and the results. An engine only says how to run one attempt of some tasks.
#include <cstddef>
#include <string>
#include <vector>

#include "trot/series/task.hpp"

namespace trot::series {

// One attempt's end, as an engine saw it.
struct Outcome {
  int exitStatus = kNoStatus;
  double wallSeconds = 0.0;
  std::string failure;  // empty when the attempt succeeded
};

// Where an engine reports the attempts it runs.
class AttemptSink {
 public:
  virtual void finished(std::size_t task, const Outcome& outcome) = 0;
  virtual void tick() = 0;  // called while waiting, so progress can show the time going by
  virtual void notice(const std::string& text) = 0;

 protected:
  ~AttemptSink() = default;
};

class Engine {
 public:
  virtual ~Engine() = default;

  // Runs every task, a failed one a second time, and returns their results in the tasks' order.
  // Creates the tasks' folders. Throws SeriesError when the engine cannot run them at all.
  std::vector<TaskResult> run(const std::vector<Task>& tasks, const Observer& observer = {});

  static constexpr int kAttempts = 2;

 protected:
  // Runs `which` (indices into tasks) once and reports each one's end to sink exactly once.
  // The tasks are checked: argv not empty, dir absolute, argv[0] absolute when it holds a '/'.
  virtual void runAttempt(const std::vector<Task>& tasks, const std::vector<std::size_t>& which, int attempt,
                          AttemptSink& sink) = 0;
};

// One line a failed task: its folder, status, attempts, and where its error output is.
// Empty when every task succeeded.
std::string failureReport(const std::vector<TaskResult>& results);

}  // namespace trot::series
