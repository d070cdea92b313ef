// The progress bar: one line that says done/total, time gone and time left; redrawn in place on
// a terminal, a line per finished task elsewhere.
#include "trot/series/progress_bar.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace trot::series {
namespace {

Progress at(std::size_t done, std::size_t total, double elapsed, double remaining, std::size_t failed = 0) {
  Progress p;
  p.done = done;
  p.total = total;
  p.elapsedSeconds = elapsed;
  p.remainingSeconds = remaining;
  p.failed = failed;
  return p;
}

TEST(ProgressBar, TheLineSaysDoneTotalAndTimes) {
  EXPECT_EQ(ProgressBar::line(at(2, 8, 41, 123), "matches", 8), "[##......]  2/8 matches  0:41 elapsed  ~2:03 left");
  EXPECT_EQ(ProgressBar::line(at(0, 8, 3, -1), "matches", 8), "[........]  0/8 matches  0:03 elapsed");
  EXPECT_EQ(ProgressBar::line(at(8, 8, 3725, 0, 1), "tasks", 4), "[####]  8/8 tasks  1:02:05 elapsed  1 failed");
}

TEST(ProgressBar, DurationsAreMinutesOrHours) {
  EXPECT_EQ(formatDuration(0), "0:00");
  EXPECT_EQ(formatDuration(59.6), "1:00");
  EXPECT_EQ(formatDuration(3600), "1:00:00");
  EXPECT_EQ(formatDuration(-5), "0:00");
}

TEST(ProgressBar, ElsewhereThanATerminalALineEachTimeATaskEnds) {
  std::ostringstream out;
  ProgressBar bar(out, false, "tasks");
  bar.update(at(0, 2, 0, -1));
  bar.update(at(0, 2, 1, -1));  // only the clock moved
  bar.update(at(1, 2, 2, 2));
  bar.note("a notice");
  bar.update(at(2, 2, 4, 0));
  bar.finish();
  const std::string text = out.str();
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(text, ProgressBar::line(at(0, 2, 0, -1), "tasks") + "\n" + ProgressBar::line(at(1, 2, 2, 2), "tasks") +
                      "\na notice\n" + ProgressBar::line(at(2, 2, 4, 0), "tasks") + "\n");
}

TEST(ProgressBar, OnATerminalOneLineRedrawnInPlace) {
  std::ostringstream out;
  ProgressBar bar(out, true, "tasks");
  bar.update(at(0, 2, 0, -1));
  bar.update(at(1, 2, 2, 2));
  bar.note("a notice");
  bar.finish();
  const std::string text = out.str();
  EXPECT_EQ(text.rfind("\r[", 0), 0u);
  // The notice clears the bar's line, stands on its own line, and the bar comes back below it.
  EXPECT_NE(text.find("\r\033[Ka notice\n" + ProgressBar::line(at(1, 2, 2, 2), "tasks")), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
}

TEST(ProgressBar, ItsObserverDrawsIt) {
  std::ostringstream out;
  ProgressBar bar(out, false, "tasks");
  const Observer observer = bar.observer();
  observer.progress(at(1, 3, 1, 2));
  observer.notice("hello");
  EXPECT_EQ(out.str(), ProgressBar::line(at(1, 3, 1, 2), "tasks") + "\nhello\n");
}

}  // namespace
}  // namespace trot::series
