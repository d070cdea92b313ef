#!/usr/bin/env bash
# A short match twice with one seed: summary.json must be identical except realtime_factor
# (wall-clock), and the outputs must all be there.
set -euo pipefail
trot="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for run in a b; do
  "$trot" match --seed 7 --minutes 0.1 --out "$work/$run" > "$work/$run.stdout"
  for f in summary.json field.png heatmap.png track.csv red1.log timing.json; do
    [[ -s "$work/$run/$f" ]] || { echo "missing $run/$f"; exit 1; }
  done
done
grep -q "final score: red" "$work/a.stdout"
diff <(grep -v realtime_factor "$work/a/summary.json") <(grep -v realtime_factor "$work/b/summary.json")
