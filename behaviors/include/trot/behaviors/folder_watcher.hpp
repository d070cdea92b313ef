#pragma once
// Watches a behaviour folder (and its subfolders) with inotify for finished writes of .lua files.
// poll() never blocks and, unless a folder is created, never allocates; it says whether something
// changed since the last call. New subfolders are watched too.
#include <string>
#include <utility>
#include <vector>

namespace trot::behaviors {

class FolderWatcher {
 public:
  explicit FolderWatcher(const std::string& folder);
  ~FolderWatcher();
  FolderWatcher(const FolderWatcher&) = delete;
  FolderWatcher& operator=(const FolderWatcher&) = delete;

  bool active() const { return fd_ >= 0; }
  // True when a .lua file was closed after writing, moved in, created or deleted.
  bool poll();

 private:
  void watch(const std::string& path);
  int fd_ = -1;
  std::vector<std::pair<int, std::string>> watches_;  // descriptor, folder
};

}  // namespace trot::behaviors
