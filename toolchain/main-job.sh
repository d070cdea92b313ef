#!/usr/bin/env bash
# The main job that ./run.sh shows a newcomer. Arguments are passed through.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/build/host/bin"
if [[ -x "$bin/trot" ]] && "$bin/trot" match --help >/dev/null 2>&1; then
  exec "$bin/trot" match "$@"
fi
exec "$bin/trot-firmware" --backend sim --lockstep --seed 1 --cycles 250 --stats "$@"
