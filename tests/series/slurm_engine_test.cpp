// Against a Slurm cluster (the local one of toolchain/slurm-local.sh, from the ctest fixture):
// the same matches on both engines give the same outputs, a task that fails once is resubmitted
// and succeeds, one that fails twice is reported, and a refused submission says why.
#include "trot/series/slurm_engine.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "series_support.hpp"
#include "trot/series/local_engine.hpp"

namespace trot::series {
namespace {

using testing::flakyTask;
using testing::readFile;
using testing::shellTask;
using testing::TempFolder;

SlurmOptions testOptions(const TempFolder& work) {
  SlurmOptions options;
  options.sharedDir = work / "slurm-files";
  options.pollSeconds = 0.25;
  options.timeoutSeconds = 240;  // the local cluster runs these in seconds; a hang is a failure
  return options;
}

// A short deterministic match, one thread so two fit on two cores, no hot reload so that an
// edit to the Lua folder during the test cannot tell the runs apart.
std::vector<Task> matches(const std::filesystem::path& root) {
  std::vector<Task> tasks;
  for (int seed = 1; seed <= 4; ++seed) {
    const auto dir = root / ("seed-" + std::to_string(seed));
    tasks.push_back(Task{{TROT_BIN, "match", "--minutes", "0.5", "--seed", std::to_string(seed), "--threads", "1",
                          "--set", "behavior.lua.hot_reload=false", "--out", dir.string()},
                         dir});
  }
  return tasks;
}

// summary.json without what the wall clock decides (the speed of the machine that ran it).
nlohmann::json withoutTiming(nlohmann::json value) {
  if (value.is_object()) {
    nlohmann::json kept = nlohmann::json::object();
    for (auto& [key, item] : value.items()) {
      const bool timing = key.find("wall") != std::string::npos || key.find("realtime") != std::string::npos ||
                          key.find("speed") != std::string::npos;
      if (!timing) kept[key] = withoutTiming(item);
    }
    return kept;
  }
  if (value.is_array()) {
    for (auto& item : value) item = withoutTiming(item);
  }
  return value;
}

void expectAllOk(const std::vector<TaskResult>& results) {
  for (const TaskResult& r : results) {
    EXPECT_TRUE(r.ok()) << r.dir << ": " << r.failure << "\n" << readFile(r.dir / kStderrFile);
    EXPECT_EQ(r.attempts, 1) << r.dir;
  }
}

TEST(SlurmEngine, TheSameMatchesGiveTheSameOutputsOnBothEngines) {
  TempFolder work;
  const std::vector<TaskResult> local = LocalEngine(2).run(matches(work / "local"));
  std::vector<Progress> progress;
  Observer observer;
  observer.progress = [&](const Progress& p) { progress.push_back(p); };
  const std::vector<TaskResult> slurm = SlurmEngine(testOptions(work)).run(matches(work / "slurm"), observer);
  expectAllOk(local);
  expectAllOk(slurm);
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.back().done, 4u);
  for (int seed = 1; seed <= 4; ++seed) {
    const std::string name = "seed-" + std::to_string(seed);
    const std::string localTrack = readFile(work / "local" / name / "track.csv");
    ASSERT_FALSE(localTrack.empty()) << name;
    EXPECT_TRUE(localTrack == readFile(work / "slurm" / name / "track.csv")) << name << ": track.csv differs";
    const auto localSummary = nlohmann::json::parse(readFile(work / "local" / name / "summary.json"));
    const auto slurmSummary = nlohmann::json::parse(readFile(work / "slurm" / name / "summary.json"));
    EXPECT_EQ(withoutTiming(localSummary), withoutTiming(slurmSummary)) << name;
    EXPECT_EQ(localSummary.at("seed"), seed);
  }
  // The seeds make different matches, so equal outputs above are not equal by accident.
  EXPECT_NE(readFile(work / "local" / "seed-1" / "track.csv"), readFile(work / "local" / "seed-2" / "track.csv"));
}

TEST(SlurmEngine, AFailedTaskIsResubmittedOnceAndAFailureTwiceReported) {
  TempFolder work;
  const std::vector<Task> tasks{shellTask(work / "good", "echo fine"), flakyTask(work / "flaky"),
                                shellTask(work / "bad", "echo broken >&2; exit 3")};
  std::vector<std::string> notices;
  Observer observer;
  observer.notice = [&](const std::string& text) { notices.push_back(text); };
  SlurmEngine engine(testOptions(work));
  const std::vector<TaskResult> results = engine.run(tasks, observer);
  EXPECT_TRUE(results[0].ok()) << results[0].failure;
  EXPECT_EQ(results[0].attempts, 1);
  EXPECT_EQ(readFile(work / "good" / kStdoutFile), "fine\n");
  EXPECT_TRUE(results[1].ok()) << results[1].failure;
  EXPECT_EQ(results[1].attempts, 2);
  EXPECT_EQ(readFile(work / "flaky" / "result"), "second\n");
  EXPECT_FALSE(results[2].ok());
  EXPECT_EQ(results[2].attempts, 2);
  EXPECT_EQ(results[2].exitStatus, 3);
  EXPECT_EQ(readFile(work / "bad" / kStderrFile), "broken\n");
  EXPECT_EQ(readFile(work / "bad" / kFirstStderrFile), "broken\n");
  const std::string report = failureReport(results);
  EXPECT_NE(report.find("task 2 (" + (work / "bad").string() + "): failed 2 times, the last with exit 3"),
            std::string::npos)
      << report;
  // Two submissions (the array, then the two failed tasks) and the retry between them.
  ASSERT_EQ(notices.size(), 3u);
  EXPECT_NE(notices[0].find("(3 tasks"), std::string::npos) << notices[0];
  EXPECT_NE(notices[1].find("2 tasks failed, running once more"), std::string::npos) << notices[1];
  EXPECT_NE(notices[2].find("(2 tasks"), std::string::npos) << notices[2];
  // The batch script reads its task from the table by the array task id.
  EXPECT_NE(readFile(engine.arrayDir() / "array.sh").find("SLURM_ARRAY_TASK_ID"), std::string::npos);
}

TEST(SlurmEngine, ARefusedSubmissionShowsSbatchsError) {
  TempFolder work;
  SlurmOptions options = testOptions(work);
  options.partition = "no-such-partition";
  try {
    SlurmEngine(options).run({shellTask(work / "t", "true")});
    FAIL() << "no error";
  } catch (const SeriesError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("sbatch refused the job array (exit 1)"), std::string::npos) << text;
    EXPECT_NE(text.find("invalid partition"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace trot::series
