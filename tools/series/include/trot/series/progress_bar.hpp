#pragma once
// A one-line progress bar for a series: redrawn in place (\r) on a terminal, and on anything
// else a plain line each time a task finishes, so logs stay readable.
#include <cstddef>
#include <ostream>
#include <string>

#include "trot/series/task.hpp"

namespace trot::series {

class ProgressBar {
 public:
  // unit names what is counted ("matches"); interactive: redraw in place.
  ProgressBar(std::ostream& out, bool interactive, std::string unit = "tasks");
  // To std::cerr, interactive when stderr is a terminal.
  static ProgressBar forStderr(std::string unit = "tasks");

  void update(const Progress& progress);
  void note(const std::string& text);  // a message on its own line, the bar redrawn below it
  void finish();                       // ends the bar's line
  // The observer that draws this bar and prints notices through it.
  Observer observer();

  // "[#######.............]  3/8 matches  0:41 elapsed  ~1:10 left  1 failed"
  static std::string line(const Progress& progress, const std::string& unit, int width = 24);

 private:
  std::ostream& out_;
  bool interactive_;
  std::string unit_;
  Progress last_;
  bool drawn_ = false;
};

// m:ss below an hour, h:mm:ss above.
std::string formatDuration(double seconds);

}  // namespace trot::series
