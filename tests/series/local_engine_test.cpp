// The local engine: a process pool of at most `jobs` children, each task in its folder with its
// output there, failures retried once and reported.
#include "trot/series/local_engine.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <string>
#include <vector>

#include "series_support.hpp"

namespace trot::series {
namespace {

using testing::flakyTask;
using testing::readFile;
using testing::shellTask;
using testing::TempFolder;

TEST(LocalEngine, EachTaskRunsInItsFolderWithItsOutputThere) {
  TempFolder work;
  std::vector<Task> tasks;
  for (int i = 0; i < 3; ++i) {
    tasks.push_back(shellTask(work / ("t" + std::to_string(i)), "echo made-$0 > made.txt; echo out; echo err >&2"));
    tasks.back().argv.push_back("task" + std::to_string(i));
  }
  const std::vector<TaskResult> results = LocalEngine(2).run(tasks);
  ASSERT_EQ(results.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const TaskResult& r = results[static_cast<std::size_t>(i)];
    const auto dir = work / ("t" + std::to_string(i));
    EXPECT_TRUE(r.ok()) << r.failure;
    EXPECT_EQ(r.exitStatus, 0);
    EXPECT_EQ(r.attempts, 1);
    EXPECT_GT(r.wallSeconds, 0.0);
    EXPECT_EQ(r.dir, dir);
    EXPECT_EQ(readFile(dir / "made.txt"), "made-task" + std::to_string(i) + "\n");
    EXPECT_EQ(readFile(dir / kStdoutFile), "out\n");
    EXPECT_EQ(readFile(dir / kStderrFile), "err\n");
  }
  EXPECT_EQ(failureReport(results), "");
}

TEST(LocalEngine, AFailingTaskIsRetriedOnceThenReported) {
  TempFolder work;
  const std::vector<Task> tasks{shellTask(work / "good", "true"), shellTask(work / "bad", "echo boom-$$ >&2; exit 3")};
  std::vector<std::string> notices;
  Observer observer;
  observer.notice = [&](const std::string& text) { notices.push_back(text); };
  const std::vector<TaskResult> results = LocalEngine(2).run(tasks, observer);
  EXPECT_TRUE(results[0].ok());
  EXPECT_EQ(results[0].attempts, 1);
  const TaskResult& bad = results[1];
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.exitStatus, 3);
  EXPECT_EQ(bad.attempts, 2);
  EXPECT_EQ(bad.failure, "exit 3");
  // Both attempts' error output is kept, and they are two different runs.
  const std::string first = readFile(work / "bad" / kFirstStderrFile);
  const std::string second = readFile(work / "bad" / kStderrFile);
  EXPECT_EQ(first.rfind("boom-", 0), 0u) << first;
  EXPECT_EQ(second.rfind("boom-", 0), 0u) << second;
  EXPECT_NE(first, second);
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_NE(notices[0].find("1 task failed, running once more"), std::string::npos) << notices[0];
  EXPECT_NE(notices[0].find((work / "bad").string()), std::string::npos) << notices[0];
  const std::string report = failureReport(results);
  EXPECT_NE(report.find("task 1 (" + (work / "bad").string() + "): failed 2 times, the last with exit 3"),
            std::string::npos)
      << report;
  EXPECT_EQ(report.find("task 0"), std::string::npos) << report;
}

TEST(LocalEngine, ATaskThatFailsOnceSucceedsOnTheRetry) {
  TempFolder work;
  const std::vector<TaskResult> results = LocalEngine(1).run({flakyTask(work / "flaky")});
  EXPECT_TRUE(results[0].ok()) << results[0].failure;
  EXPECT_EQ(results[0].attempts, 2);
  EXPECT_EQ(readFile(work / "flaky" / "result"), "second\n");
  EXPECT_EQ(readFile(work / "flaky" / kFirstStderrFile), "first\n");
}

TEST(LocalEngine, ASignalAndAMissingProgramAreStatusesLikeTheShellGives) {
  TempFolder work;
  const std::vector<Task> tasks{shellTask(work / "killed", "kill -9 $$"),
                                Task{{"/nonexistent/program"}, work / "missing"}};
  const std::vector<TaskResult> results = LocalEngine(2).run(tasks);
  EXPECT_EQ(results[0].exitStatus, 128 + 9);
  EXPECT_NE(results[0].failure.find("killed by signal 9"), std::string::npos) << results[0].failure;
  EXPECT_EQ(results[1].exitStatus, 127);
  EXPECT_EQ(results[1].attempts, 2);
  EXPECT_NE(readFile(work / "missing" / kStderrFile).find("cannot start /nonexistent/program"), std::string::npos);
}

TEST(LocalEngine, NeverRunsMoreThanItsJobsAtOnce) {
  TempFolder work;
  const auto running = work / "running";
  std::filesystem::create_directories(running);
  // Each task is in `running` while it runs and writes how many it saw there, itself included.
  std::vector<Task> tasks;
  for (int i = 0; i < 6; ++i) {
    tasks.push_back(shellTask(work / ("t" + std::to_string(i)),
                              "touch \"$1/$0\"; sleep 0.2; ls \"$1\" | wc -l > seen; rm \"$1/$0\""));
    tasks.back().argv.push_back("t" + std::to_string(i));
    tasks.back().argv.push_back(running.string());
  }
  const std::vector<TaskResult> results = LocalEngine(2).run(tasks);
  for (int i = 0; i < 6; ++i) {
    ASSERT_TRUE(results[static_cast<std::size_t>(i)].ok()) << results[static_cast<std::size_t>(i)].failure;
    const int seen = std::stoi(readFile(work / ("t" + std::to_string(i)) / "seen"));
    EXPECT_GE(seen, 1);
    EXPECT_LE(seen, 2) << "task " << i;
  }
}

TEST(LocalEngine, RunsItsJobsAtTheSameTime) {
  TempFolder work;
  // Each of the two waits for the other's file: they can only both succeed side by side.
  const std::string script =
      "touch \"$1/$0\"; n=0; while [ ! -e \"$1/$2\" ]; do n=$((n + 1)); [ $n -lt 200 ] || exit 1; sleep 0.05; done";
  const std::string flags = work.path().string();
  const std::vector<Task> tasks{Task{{"/bin/sh", "-c", script, "a.ready", flags, "b.ready"}, work / "a"},
                                Task{{"/bin/sh", "-c", script, "b.ready", flags, "a.ready"}, work / "b"}};
  const std::vector<TaskResult> results = LocalEngine(2).run(tasks);
  EXPECT_TRUE(results[0].ok()) << results[0].failure;
  EXPECT_TRUE(results[1].ok()) << results[1].failure;
  EXPECT_EQ(results[0].attempts, 1);
  EXPECT_EQ(results[1].attempts, 1);
}

TEST(LocalEngine, ProgressCountsUpToTheTotal) {
  TempFolder work;
  std::vector<Task> tasks;
  for (int i = 0; i < 4; ++i) tasks.push_back(shellTask(work / ("t" + std::to_string(i)), "sleep 0.05"));
  std::vector<Progress> seen;
  Observer observer;
  observer.progress = [&](const Progress& p) { seen.push_back(p); };
  LocalEngine(2).run(tasks, observer);
  ASSERT_GE(seen.size(), 5u);  // the start and each task's end
  EXPECT_EQ(seen.front().done, 0u);
  EXPECT_LT(seen.front().remainingSeconds, 0.0);
  for (std::size_t i = 1; i < seen.size(); ++i) {
    EXPECT_GE(seen[i].done, seen[i - 1].done);
    EXPECT_GE(seen[i].elapsedSeconds, seen[i - 1].elapsedSeconds);
    EXPECT_EQ(seen[i].total, 4u);
  }
  EXPECT_EQ(seen.back().done, 4u);
  EXPECT_EQ(seen.back().failed, 0u);
  EXPECT_EQ(seen.back().remainingSeconds, 0.0);
}

TEST(LocalEngine, AProgramPathIsTakenFromTheCallersFolderNotTheTasks) {
  TempFolder work;
  const auto script = work / "hello.sh";
  std::ofstream(script) << "#!/bin/sh\necho hello > hello.txt\n";
  std::filesystem::permissions(script, std::filesystem::perms::owner_all);
  const auto before = std::filesystem::current_path();
  std::filesystem::current_path(work.path());
  const std::vector<TaskResult> results = LocalEngine(1).run({Task{{"./hello.sh"}, "sub"}});
  std::filesystem::current_path(before);
  EXPECT_TRUE(results[0].ok()) << results[0].failure;
  EXPECT_EQ(results[0].dir, work / "sub");
  EXPECT_EQ(readFile(work / "sub" / "hello.txt"), "hello\n");
}

TEST(LocalEngine, RefusesWhatItCannotRun) {
  EXPECT_THROW(LocalEngine(0), SeriesError);
  TempFolder work;
  EXPECT_THROW(LocalEngine(1).run({Task{{}, work / "empty"}}), SeriesError);
  EXPECT_THROW(LocalEngine(1).run({Task{{"true"}, ""}}), SeriesError);
}

}  // namespace
}  // namespace trot::series
