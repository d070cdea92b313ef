#!/usr/bin/env bash
# Configure and build one preset (default: host). Shared by run.sh, test.sh and the Makefile.
set -euo pipefail
preset="${1:-host}"
shift || true
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
jobs="${TROT_JOBS:-$(nproc)}"
if [[ ! -f "build/$preset/build.ninja" ]]; then
  cmake --preset "$preset" "$@" >/dev/null
fi
cmake --build --preset "$preset" -j "$jobs"
