#pragma once
// Watches a behaviour folder (and its subfolders) with inotify for finished writes of .lua files.
// poll() never blocks and never allocates; it says whether something changed since the last call.
#include <string>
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
  int fd_ = -1;
  std::vector<int> watches_;
};

}  // namespace trot::behaviors
