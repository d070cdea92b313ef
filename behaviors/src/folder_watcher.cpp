#include "trot/behaviors/folder_watcher.hpp"

#include <sys/inotify.h>
#include <unistd.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <string_view>

namespace trot::behaviors {
namespace {
// Editors save by writing in place (CLOSE_WRITE) or by writing a temporary and renaming it
// (MOVED_TO); both count, and so do new and deleted modules.
constexpr std::uint32_t kMask = IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE | IN_MOVED_FROM;
}  // namespace

FolderWatcher::FolderWatcher(const std::string& folder) {
  fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd_ < 0) return;
  std::error_code ec;
  watch(folder);
  for (auto it = std::filesystem::recursive_directory_iterator(folder, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
    if (it->is_directory(ec)) watch(it->path().string());
  if (watches_.empty()) {
    ::close(fd_);
    fd_ = -1;
  }
}

void FolderWatcher::watch(const std::string& path) {
  const int wd = inotify_add_watch(fd_, path.c_str(), kMask);
  if (wd >= 0) watches_.emplace_back(wd, path);
}

FolderWatcher::~FolderWatcher() {
  if (fd_ >= 0) ::close(fd_);
}

bool FolderWatcher::poll() {
  if (fd_ < 0) return false;
  bool changed = false;
  // Not cleared: read() fills what it returns, and this runs on every cognition cycle.
  alignas(inotify_event) std::array<char, 4096> buffer;  // NOLINT(cppcoreguidelines-pro-type-member-init)
  for (;;) {
    const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
    if (n <= 0) break;
    for (ssize_t off = 0; off < n;) {
      inotify_event event{};
      std::memcpy(&event, buffer.data() + off, sizeof(event));
      const std::string_view name(
          buffer.data() + off + static_cast<ssize_t>(sizeof(event)),
          event.len > 0 ? std::strlen(buffer.data() + off + static_cast<ssize_t>(sizeof(event))) : 0);
      // An in-place save shows up as CREATE then CLOSE_WRITE; only a finished file counts.
      const bool finished = (event.mask & (IN_CLOSE_WRITE | IN_MOVED_TO | IN_DELETE | IN_MOVED_FROM)) != 0;
      if (finished && name.size() > 4 && name.substr(name.size() - 4) == ".lua") changed = true;
      if ((event.mask & IN_ISDIR) != 0 && (event.mask & (IN_CREATE | IN_MOVED_TO)) != 0) {
        for (std::size_t i = 0; i < watches_.size(); ++i)
          if (watches_[i].first == event.wd) {
            watch(watches_[i].second + "/" + std::string(name));
            break;
          }
        changed = true;  // a folder moved in may bring modules
      }
      off += static_cast<ssize_t>(sizeof(inotify_event)) + static_cast<ssize_t>(event.len);
    }
  }
  return changed;
}

}  // namespace trot::behaviors
