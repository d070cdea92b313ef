#pragma once
// Helpers shared by the series tests: a temporary folder and whole-file reads.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "trot/series/task.hpp"

namespace trot::series::testing {

// A fresh folder under the system's temporary folder, removed at the end unless the test failed
// (then its tasks' output is there to read).
class TempFolder {
 public:
  TempFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "trot-series-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempFolder() {
    if (!::testing::Test::HasFailure()) {
      std::error_code ignored;
      std::filesystem::remove_all(path_, ignored);
    }
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A task that runs a shell script in its folder.
inline Task shellTask(const std::filesystem::path& dir, const std::string& script) {
  return Task{{"/bin/sh", "-c", script}, dir};
}

// A task that fails on its first attempt and succeeds on the second: the first leaves a file.
inline Task flakyTask(const std::filesystem::path& dir) {
  return shellTask(dir, "if [ -e tried ]; then echo second > result; else touch tried; echo first >&2; exit 1; fi");
}

}  // namespace trot::series::testing
