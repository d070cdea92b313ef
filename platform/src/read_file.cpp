#include "trot/util/read_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace trot {

bool readFileCapped(const std::string& path, std::size_t maxBytes, std::string& out, std::string& error) {
  out.clear();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    error = path + ": cannot open: " + std::strerror(errno);
    return false;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
    error = path + ": not a file";
    ::close(fd);
    return false;
  }
  if (S_ISREG(st.st_mode) && static_cast<std::size_t>(st.st_size) > maxBytes) {
    error = path + ": " + std::to_string(st.st_size) + " bytes, larger than the cap of " + std::to_string(maxBytes) +
            " bytes";
    ::close(fd);
    return false;
  }
  // Read to the cap plus one byte: a device or a growing file shows itself by reaching it.
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EAGAIN) {
      error = path + ": not a regular file (reading it would block)";
      ::close(fd);
      return false;
    }
    if (n < 0) {
      error = path + ": read failed: " + std::strerror(errno);
      ::close(fd);
      return false;
    }
    if (n == 0) break;
    if (out.size() + static_cast<std::size_t>(n) > maxBytes) {
      error = path + ": larger than the cap of " + std::to_string(maxBytes) + " bytes (a device or a growing file?)";
      ::close(fd);
      out.clear();
      return false;
    }
    out.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return true;
}

}  // namespace trot
