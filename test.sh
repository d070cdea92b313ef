#!/usr/bin/env bash
# Set up, build, and run every test.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$root/toolchain/install-deps.sh"
"$root/toolchain/build.sh" host
cd "$root"
ctest --preset host "$@"
# Coverage-guided fuzzing, each target for a short time (TROT_SKIP_FUZZ=1 skips; longer runs:
# toolchain/fuzz.sh SECONDS).
if [[ "${TROT_SKIP_FUZZ:-0}" != 1 ]]; then "$root/toolchain/fuzz.sh" "${TROT_FUZZ_SECONDS:-10}"; fi
"$root/toolchain/cross-test.sh"  # aarch64 and armhf builds, unit tests under qemu, packages; aarch64 deploy and HIL tests (TROT_SKIP_CROSS=1 skips)
