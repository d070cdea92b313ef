// The Slurm engine's files, without a cluster: the task table reads back as the same words, the
// batch script runs a task of it as Slurm would and leaves its done marker, and the engine's
// refusals come before anything is submitted.
#include "slurm_files.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <string>
#include <vector>

#include "series_support.hpp"
#include "trot/series/slurm_engine.hpp"

namespace trot::series {
namespace {

using testing::readFile;
using testing::TempFolder;

// Runs the batch script for one array task, as slurmstepd would, without Slurm.
int runScriptAsArrayTask(const std::filesystem::path& arrayDir, int id) {
  const std::string command = "SLURM_ARRAY_TASK_ID=" + std::to_string(id) + " bash " +
                              slurm::shellQuote((arrayDir / slurm::kScriptFile).string()) + " > /dev/null 2>&1";
  return std::system(command.c_str());
}

void writeArray(const std::filesystem::path& arrayDir, const std::vector<Task>& tasks) {
  std::filesystem::create_directories(arrayDir / slurm::kDoneDir);
  std::ofstream(arrayDir / slurm::kTableFile) << slurm::taskTable(tasks);
  std::ofstream(arrayDir / slurm::kScriptFile) << slurm::batchScript(arrayDir, tasks.size());
}

TEST(SlurmFiles, TheTableGivesTheScriptTheSameWords) {
  TempFolder work;
  const std::vector<std::string> words{"it's", "two words", "$HOME", "`date`", "back\\slash", "", "*"};
  std::vector<std::string> argv{"/bin/sh", "-c", "for w in \"$@\"; do printf '[%s]\\n' \"$w\"; done", "sh"};
  argv.insert(argv.end(), words.begin(), words.end());
  const auto dir = work / "it's a folder";
  std::filesystem::create_directories(dir);
  writeArray(work / "array", {Task{{"/bin/true"}, work / "other"}, Task{argv, dir}});
  ASSERT_EQ(runScriptAsArrayTask(work / "array", 1), 0);
  std::string expected;
  for (const std::string& w : words) expected += "[" + w + "]\n";
  EXPECT_EQ(readFile(dir / kStdoutFile), expected);
  const auto outcome = slurm::readMarker(work / "array", 1);
  ASSERT_TRUE(outcome.has_value());
  EXPECT_EQ(outcome->exitStatus, 0);
  EXPECT_EQ(outcome->failure, "");
  EXPECT_GE(outcome->wallSeconds, 0.0);
  EXPECT_FALSE(slurm::readMarker(work / "array", 0).has_value());  // task 0 did not run
}

TEST(SlurmFiles, TheMarkerHoldsTheTasksExitStatus) {
  TempFolder work;
  const auto dir = work / "t";
  std::filesystem::create_directories(dir);
  writeArray(work / "array", {Task{{"/bin/sh", "-c", "echo oops >&2; exit 5"}, dir}, Task{{"/no/such/program"}, dir}});
  runScriptAsArrayTask(work / "array", 0);
  const auto failed = slurm::readMarker(work / "array", 0);
  ASSERT_TRUE(failed.has_value());
  EXPECT_EQ(failed->exitStatus, 5);
  EXPECT_EQ(failed->failure, "exit 5");
  EXPECT_EQ(readFile(dir / kStderrFile), "oops\n");
  runScriptAsArrayTask(work / "array", 1);
  const auto missing = slurm::readMarker(work / "array", 1);
  ASSERT_TRUE(missing.has_value());
  EXPECT_EQ(missing->exitStatus, 127);  // as the local engine gives it
}

TEST(SlurmFiles, TheScriptAsksForTheWholeArrayAndWritesSlurmsLogBesideIt) {
  const std::string script = slurm::batchScript("/shared/a", 4);
  EXPECT_NE(script.find("#SBATCH --array=0-3\n"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --output=/shared/a/slurm-%A_%a.out\n"), std::string::npos);
  EXPECT_EQ(script.rfind("#!/bin/bash\n", 0), 0u);
}

TEST(SlurmFiles, ArraySpecsAreRangesAndLists) {
  EXPECT_EQ(slurm::arraySpec({0, 1, 2, 3}), "0-3");
  EXPECT_EQ(slurm::arraySpec({2}), "2");
  EXPECT_EQ(slurm::arraySpec({1, 4, 5, 6, 9}), "1,4-6,9");
}

TEST(SlurmFiles, ANewlineInATaskIsRefused) {
  EXPECT_THROW(slurm::taskTable({Task{{"echo", "two\nlines"}, "/tmp/x"}}), SeriesError);
}

TEST(SlurmSetup, AMissingSbatchIsSaidBeforeAnythingRuns) {
  TempFolder work;
  SlurmOptions options;
  options.sharedDir = work / "shared";
  options.binDir = work / "no-slurm-here";
  try {
    SlurmEngine(options).run({Task{{"true"}, work / "t"}});
    FAIL() << "no error";
  } catch (const SeriesError& e) {
    EXPECT_NE(std::string(e.what()).find("sbatch not found in " + (work / "no-slurm-here").string()), std::string::npos)
        << e.what();
  }
}

TEST(SlurmSetup, ASharedFolderIsRequired) {
  TempFolder work;
  try {
    SlurmEngine(SlurmOptions{}).run({Task{{"true"}, work / "t"}});
    FAIL() << "no error";
  } catch (const SeriesError& e) {
    EXPECT_NE(std::string(e.what()).find("no shared folder"), std::string::npos) << e.what();
  }
}

TEST(SlurmSetup, OptionsComeFromTheEnvironment) {
  ::setenv("TROT_SLURM_PARTITION", "gpu", 1);
  ::setenv("TROT_SLURM_ACCOUNT", "robots", 1);
  ::setenv("TROT_SLURM_SHARED", "/shared/trot", 1);
  ::setenv("TROT_SLURM_ARGS", "--time=30  --mem=2G", 1);
  const SlurmOptions options = SlurmOptions::fromEnvironment();
  for (const char* name : {"TROT_SLURM_PARTITION", "TROT_SLURM_ACCOUNT", "TROT_SLURM_SHARED", "TROT_SLURM_ARGS"}) {
    ::unsetenv(name);
  }
  EXPECT_EQ(options.partition, "gpu");
  EXPECT_EQ(options.account, "robots");
  EXPECT_EQ(options.sharedDir, "/shared/trot");
  EXPECT_EQ(options.extraArgs, (std::vector<std::string>{"--time=30", "--mem=2G"}));
  EXPECT_TRUE(options.binDir.empty());
}

}  // namespace
}  // namespace trot::series
