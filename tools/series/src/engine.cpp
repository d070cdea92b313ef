#include "trot/series/engine.hpp"

#include <chrono>
#include <filesystem>
#include <sstream>
#include <system_error>

namespace trot::series {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// What runAttempt may rely on: absolute folders that exist, and a program path that no longer
// depends on the working directory (the task runs in its own folder).
std::vector<Task> checked(const std::vector<Task>& tasks) {
  std::vector<Task> result = tasks;
  for (std::size_t i = 0; i < result.size(); ++i) {
    Task& task = result[i];
    if (task.argv.empty() || task.argv[0].empty()) throw SeriesError("task " + std::to_string(i) + ": no command");
    if (task.dir.empty()) throw SeriesError("task " + std::to_string(i) + ": no folder");
    task.dir = fs::absolute(task.dir).lexically_normal();
    if (task.argv[0].find('/') != std::string::npos) task.argv[0] = fs::absolute(task.argv[0]).lexically_normal();
    std::error_code error;
    fs::create_directories(task.dir, error);
    if (error)
      throw SeriesError("task " + std::to_string(i) + ": cannot make " + task.dir.string() + ": " + error.message());
  }
  return result;
}

// The first attempt's output stays beside the second's, for the failure report.
void keepFirstAttemptOutput(const fs::path& dir) {
  std::error_code ignored;
  fs::rename(dir / kStdoutFile, dir / kFirstStdoutFile, ignored);
  fs::rename(dir / kStderrFile, dir / kFirstStderrFile, ignored);
}

class Tracker final : public AttemptSink {
 public:
  Tracker(std::vector<TaskResult>& results, const Observer& observer) : results_(results), observer_(observer) {
    progress_.total = results.size();
  }

  void begin(int attempt, const std::vector<std::size_t>& which) {
    attempt_ = attempt;
    waiting_.assign(results_.size(), false);
    for (std::size_t task : which) waiting_[task] = true;
    retry_.clear();
  }

  void finished(std::size_t task, const Outcome& outcome) override {
    if (task >= waiting_.size() || !waiting_[task]) return;  // not this attempt's, or told twice
    waiting_[task] = false;
    TaskResult& result = results_[task];
    result.exitStatus = outcome.exitStatus;
    result.wallSeconds = outcome.wallSeconds;
    result.failure = outcome.failure;
    result.attempts = attempt_;
    if (result.ok() || attempt_ == Engine::kAttempts) {
      ++progress_.done;
      if (!result.ok()) ++progress_.failed;
    } else {
      retry_.push_back(task);
    }
    publish();
  }

  void tick() override {
    if (Clock::now() - lastPublished_ >= std::chrono::seconds(1)) publish();
  }

  void notice(const std::string& text) override {
    if (observer_.notice) observer_.notice(text);
  }

  // The tasks of this attempt whose end the engine never reported count as failed.
  void closeAttempt() {
    for (std::size_t task = 0; task < waiting_.size(); ++task) {
      if (waiting_[task]) finished(task, Outcome{kNoStatus, 0.0, "the engine reported no result"});
    }
  }

  const std::vector<std::size_t>& retry() const { return retry_; }

  void publish() {
    lastPublished_ = Clock::now();
    progress_.elapsedSeconds = std::chrono::duration<double>(lastPublished_ - start_).count();
    const std::size_t left = progress_.total - progress_.done;
    progress_.remainingSeconds = progress_.done == 0 ? -1.0
                                                     : progress_.elapsedSeconds / static_cast<double>(progress_.done) *
                                                           static_cast<double>(left);
    if (observer_.progress) observer_.progress(progress_);
  }

 private:
  std::vector<TaskResult>& results_;
  const Observer& observer_;
  Progress progress_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point lastPublished_ = start_;
  int attempt_ = 0;
  std::vector<bool> waiting_;
  std::vector<std::size_t> retry_;
};

std::string retryNotice(const std::vector<std::size_t>& retry, const std::vector<TaskResult>& results) {
  std::ostringstream text;
  text << retry.size() << (retry.size() == 1 ? " task" : " tasks") << " failed, running once more:";
  for (std::size_t task : retry)
    text << "\n  task " << task << " (" << results[task].dir.string() << "): " << results[task].failure;
  return text.str();
}

}  // namespace

std::vector<TaskResult> Engine::run(const std::vector<Task>& tasks, const Observer& observer) {
  const std::vector<Task> prepared = checked(tasks);
  std::vector<TaskResult> results(prepared.size());
  for (std::size_t i = 0; i < prepared.size(); ++i) results[i].dir = prepared[i].dir;
  Tracker tracker(results, observer);
  tracker.publish();
  std::vector<std::size_t> which(prepared.size());
  for (std::size_t i = 0; i < which.size(); ++i) which[i] = i;
  for (int attempt = 1; attempt <= kAttempts && !which.empty(); ++attempt) {
    tracker.begin(attempt, which);
    runAttempt(prepared, which, attempt, tracker);
    tracker.closeAttempt();
    which = tracker.retry();
    if (which.empty()) break;
    tracker.notice(retryNotice(which, results));
    for (std::size_t task : which) keepFirstAttemptOutput(prepared[task].dir);
  }
  return results;
}

std::string failureReport(const std::vector<TaskResult>& results) {
  std::ostringstream text;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const TaskResult& r = results[i];
    if (r.ok()) continue;
    text << "task " << i << " (" << r.dir.string() << "): ";
    if (r.attempts > 1) text << "failed " << r.attempts << " times, the last with ";
    text << r.failure;
    text << "; error output in " << (r.dir / kStderrFile).string();
    if (r.attempts > 1) text << " (first attempt: " << (r.dir / kFirstStderrFile).string() << ")";
    text << "\n";
  }
  return text.str();
}

}  // namespace trot::series
