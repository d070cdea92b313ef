#!/usr/bin/env bash
# Set up, build, and run every test.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$root/toolchain/install-deps.sh"
"$root/toolchain/build.sh" host
cd "$root"
ctest --preset host "$@"
"$root/toolchain/cross-test.sh"  # aarch64 and armhf builds, unit tests under qemu, packages; aarch64 deploy and HIL tests (TROT_SKIP_CROSS=1 skips)
