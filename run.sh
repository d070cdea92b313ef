#!/usr/bin/env bash
# Set up, build, and run the main job. Extra arguments go to the main job.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$root/toolchain/install-deps.sh"
"$root/toolchain/build.sh" host
exec "$root/toolchain/main-job.sh" "$@"
