#pragma once

namespace trot::build {
// The commit the binary was built from, with "-dirty" when tracked files had changes.
const char* gitCommit();
const char* version();
}  // namespace trot::build
