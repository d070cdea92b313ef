#pragma once
// Reads a whole file with a size cap, for every file the robot loads (configs, the robot model,
// motions, colour tables). A path such as /dev/zero, a FIFO or a runaway file would otherwise be
// read until the allocation fails; here it is refused after `maxBytes` with an error that names
// the file and the cap.
#include <cstddef>
#include <string>

namespace trot {

// Caps for the kinds of file (the largest real one is a fraction of its cap).
inline constexpr std::size_t kMaxConfigFileBytes = std::size_t{4} << 20;
inline constexpr std::size_t kMaxColorTableBytes = std::size_t{64} << 20;
inline constexpr std::size_t kMaxMotionFileBytes = std::size_t{4} << 20;

// True with the contents in `out`; false with `error` ("PATH: cannot open: ...", "PATH: larger
// than the cap of N bytes", "PATH: not a regular file").
bool readFileCapped(const std::string& path, std::size_t maxBytes, std::string& out, std::string& error);

}  // namespace trot
