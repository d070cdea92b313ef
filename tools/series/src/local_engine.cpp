#include "trot/series/local_engine.hpp"

#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <thread>

#include "process.hpp"

namespace trot::series {
namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  pid_t pid;
  std::size_t task;
  Clock::time_point start;
};

// Children still running when runAttempt leaves early (an observer threw) are stopped and
// reaped, so none outlives the series as an orphan.
class RunningSet {
 public:
  ~RunningSet() {
    for (const Running& r : running) {
      ::kill(r.pid, SIGTERM);
      int status = 0;
      ::waitpid(r.pid, &status, 0);
    }
  }
  std::vector<Running> running;
};

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// A task that cannot start fails like one the shell cannot find: status 127, the reason in its
// error output (as bash writes it under the Slurm engine).
Outcome notStarted(const Task& task, const std::string& error) {
  std::ofstream(task.dir / kStderrFile) << error << "\n";
  return Outcome{127, 0.0, describeStatus(127)};
}

Outcome ended(int waitStatus, Clock::time_point start) {
  const int status = shellStatus(waitStatus);
  return Outcome{status, secondsSince(start), describeStatus(status)};
}

}  // namespace

LocalEngine::LocalEngine(int jobs) : jobs_(jobs) {
  if (jobs < 1) throw SeriesError("local engine: jobs must be at least 1, not " + std::to_string(jobs));
}

void LocalEngine::runAttempt(const std::vector<Task>& tasks, const std::vector<std::size_t>& which, int /*attempt*/,
                             AttemptSink& sink) {
  RunningSet set;
  std::vector<Running>& running = set.running;
  std::size_t next = 0;
  while (next < which.size() || !running.empty()) {
    while (running.size() < static_cast<std::size_t>(jobs_) && next < which.size()) {
      const std::size_t task = which[next++];
      std::string error;
      const Clock::time_point start = Clock::now();
      const pid_t pid = spawnTask(tasks[task], error);
      if (pid < 0) {
        sink.finished(task, notStarted(tasks[task], error));
      } else {
        running.push_back(Running{pid, task, start});
      }
    }
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      const pid_t result = ::waitpid(it->pid, &status, WNOHANG);
      const int waitError = errno;
      if (result == 0 || (result < 0 && waitError == EINTR)) {
        ++it;
        continue;
      }
      const Running done = *it;
      it = running.erase(it);
      reaped = true;
      if (result == done.pid) {
        sink.finished(done.task, ended(status, done.start));
      } else {
        sink.finished(done.task, Outcome{kNoStatus, secondsSince(done.start),
                                         std::string("waitpid: ") + std::strerror(waitError)});
      }
    }
    if (!reaped) {
      sink.tick();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
}

}  // namespace trot::series
