#include "slurm_files.hpp"

#include <fstream>
#include <sstream>

#include "process.hpp"

namespace trot::series::slurm {

std::string shellQuote(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

std::string taskTable(const std::vector<Task>& tasks) {
  std::string table;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    std::vector<std::string> words{tasks[i].dir.string()};
    words.insert(words.end(), tasks[i].argv.begin(), tasks[i].argv.end());
    for (std::size_t w = 0; w < words.size(); ++w) {
      if (words[w].find('\n') != std::string::npos) {
        throw SeriesError("task " + std::to_string(i) + ": a newline in '" + words[w] +
                          "', which the Slurm engine's task table (a line a task) cannot carry");
      }
      table += (w == 0 ? "" : " ") + shellQuote(words[w]);
    }
    table += "\n";
  }
  return table;
}

std::string batchScript(const std::filesystem::path& arrayDir, std::size_t taskCount) {
  const std::string dir = arrayDir.string();
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "#SBATCH --job-name=trot-series\n"
    << "#SBATCH --array=0-" << taskCount - 1 << "\n"
    << "#SBATCH --output=" << dir << "/slurm-%A_%a.out\n"
    << "#SBATCH --chdir=" << dir << "\n"
    << "# One task of a series: line SLURM_ARRAY_TASK_ID + 1 of the table is its folder and command\n"
    << "# line, shell-quoted. The task runs in its folder; its exit status and start and end times go\n"
    << "# to a done marker, renamed into place so that a reader never sees half of one.\n"
    << "set -u\n"
    << "array=" << shellQuote(dir) << "\n"
    << "id=$SLURM_ARRAY_TASK_ID\n"
    << "line=$(sed -n \"$((id + 1))p\" \"$array/" << kTableFile << "\")\n"
    << "eval \"set -- $line\"\n"
    << "dir=$1\n"
    << "shift\n"
    << "start=$(date +%s.%N)\n"
    << "if cd \"$dir\"; then\n"
    << "  \"$@\" </dev/null >" << kStdoutFile << " 2>" << kStderrFile << "\n"
    << "  status=$?\n"
    << "else\n"
    << "  status=126\n"
    << "fi\n"
    << "end=$(date +%s.%N)\n"
    << "printf '%s %s %s\\n' \"$status\" \"$start\" \"$end\" >\"$array/" << kDoneDir << "/$id.tmp\"\n"
    << "mv \"$array/" << kDoneDir << "/$id.tmp\" \"$array/" << kDoneDir << "/$id\"\n";
  return s.str();
}

std::string arraySpec(const std::vector<std::size_t>& which) {
  std::string spec;
  for (std::size_t i = 0; i < which.size();) {
    std::size_t j = i;
    while (j + 1 < which.size() && which[j + 1] == which[j] + 1) ++j;
    if (!spec.empty()) spec += ",";
    spec += std::to_string(which[i]);
    if (j > i) spec += "-" + std::to_string(which[j]);
    i = j + 1;
  }
  return spec;
}

std::filesystem::path markerPath(const std::filesystem::path& arrayDir, std::size_t task) {
  return arrayDir / kDoneDir / std::to_string(task);
}

std::optional<Outcome> readMarker(const std::filesystem::path& arrayDir, std::size_t task) {
  std::ifstream in(markerPath(arrayDir, task));
  if (!in) return std::nullopt;
  int status = kNoStatus;
  double start = 0.0;
  double end = 0.0;
  if (!(in >> status >> start >> end)) {
    return Outcome{kNoStatus, 0.0, "unreadable done marker " + markerPath(arrayDir, task).string()};
  }
  return Outcome{status, end - start, describeStatus(status)};
}

}  // namespace trot::series::slurm
