#include "process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <sstream>

extern char** environ;

namespace trot::series {
namespace {

std::vector<char*> argvPointers(const std::vector<std::string>& argv) {
  std::vector<char*> pointers;
  for (const std::string& arg : argv) pointers.push_back(const_cast<char*>(arg.c_str()));
  pointers.push_back(nullptr);
  return pointers;
}

// A child starts with default signal handling and no blocked signals, whatever this process
// (a CLI that ignores SIGPIPE, a test runner) has set for itself.
class SpawnAttributes {
 public:
  SpawnAttributes() {
    posix_spawnattr_init(&attributes_);
    sigset_t all;
    sigfillset(&all);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigdefault(&attributes_, &all);
    posix_spawnattr_setsigmask(&attributes_, &none);
    posix_spawnattr_setflags(&attributes_, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  }
  ~SpawnAttributes() { posix_spawnattr_destroy(&attributes_); }
  SpawnAttributes(const SpawnAttributes&) = delete;
  SpawnAttributes& operator=(const SpawnAttributes&) = delete;
  const posix_spawnattr_t* get() const { return &attributes_; }

 private:
  posix_spawnattr_t attributes_;
};

class FileActions {
 public:
  FileActions() { posix_spawn_file_actions_init(&actions_); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

class Pipe {
 public:
  Pipe() {
    if (::pipe2(fds_.data(), O_CLOEXEC) != 0) fds_ = {-1, -1};
  }
  ~Pipe() {
    closeRead();
    closeWrite();
  }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;
  bool ok() const { return fds_[0] >= 0; }
  int readEnd() const { return fds_[0]; }
  int writeEnd() const { return fds_[1]; }
  void closeRead() { closeFd(fds_[0]); }
  void closeWrite() { closeFd(fds_[1]); }

 private:
  static void closeFd(int& fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
  std::array<int, 2> fds_{};
};

// Reads both pipes to their ends; reading them in turn would deadlock on a child that fills one.
void drain(Pipe& out, Pipe& err, Captured& captured) {
  std::array<pollfd, 2> fds{pollfd{out.readEnd(), POLLIN, 0}, pollfd{err.readEnd(), POLLIN, 0}};
  std::array<std::string*, 2> sinks{&captured.out, &captured.err};
  int open = 2;
  while (open > 0) {
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      return;
    }
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      std::array<char, 4096> buffer{};
      const ssize_t n = ::read(fds[i].fd, buffer.data(), buffer.size());
      if (n > 0) {
        sinks[i]->append(buffer.data(), static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        fds[i].fd = -1;
        --open;
      }
    }
  }
}

int waitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return kNoStatus;
  }
  return shellStatus(status);
}

}  // namespace

pid_t spawnTask(const Task& task, std::string& error) {
  const std::string dir = task.dir.string();
  const std::string out = (task.dir / kStdoutFile).string();
  const std::string err = (task.dir / kStderrFile).string();
  FileActions actions;
  posix_spawn_file_actions_addchdir_np(actions.get(), dir.c_str());
  posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(actions.get(), STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const SpawnAttributes attributes;
  std::vector<char*> args = argvPointers(task.argv);
  pid_t pid = -1;
  const int result = ::posix_spawnp(&pid, args[0], actions.get(), attributes.get(), args.data(), environ);
  if (result != 0) {
    error = "cannot start " + task.argv[0] + ": " + std::strerror(result);
    return -1;
  }
  return pid;
}

int shellStatus(int waitStatus) {
  if (WIFEXITED(waitStatus)) return WEXITSTATUS(waitStatus);
  if (WIFSIGNALED(waitStatus)) return 128 + WTERMSIG(waitStatus);
  return kNoStatus;
}

std::string describeStatus(int exitStatus) {
  if (exitStatus == 0) return "";
  if (exitStatus == kNoStatus) return "no exit status";
  if (exitStatus > 128 && exitStatus < 128 + NSIG) {
    const int signal = exitStatus - 128;
    return "killed by signal " + std::to_string(signal) + " (" + ::strsignal(signal) + ")";
  }
  return "exit " + std::to_string(exitStatus);
}

Captured capture(const std::vector<std::string>& argv) {
  Pipe out;
  Pipe err;
  if (!out.ok() || !err.ok()) throw SeriesError("cannot make a pipe for " + argv[0] + ": " + std::strerror(errno));
  FileActions actions;
  posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(actions.get(), out.writeEnd(), STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(actions.get(), err.writeEnd(), STDERR_FILENO);
  const SpawnAttributes attributes;
  std::vector<char*> args = argvPointers(argv);
  pid_t pid = -1;
  const int result = ::posix_spawnp(&pid, args[0], actions.get(), attributes.get(), args.data(), environ);
  if (result != 0) throw SeriesError("cannot start " + argv[0] + ": " + std::strerror(result));
  out.closeWrite();
  err.closeWrite();
  Captured captured;
  drain(out, err, captured);
  captured.exitStatus = waitFor(pid);
  return captured;
}

std::filesystem::path findProgram(const std::string& name, const std::filesystem::path& binDir) {
  std::vector<std::filesystem::path> folders;
  if (!binDir.empty()) {
    folders.push_back(binDir);
  } else if (const char* path = std::getenv("PATH")) {
    std::stringstream list(path);
    for (std::string folder; std::getline(list, folder, ':');) folders.emplace_back(folder.empty() ? "." : folder);
  }
  for (const auto& folder : folders) {
    const std::filesystem::path candidate = folder / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

}  // namespace trot::series
