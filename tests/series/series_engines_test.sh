#!/usr/bin/env bash
# `trot series` on both engines: the same small series (4 matches of 30 s) through the local Slurm
# cluster (--engine slurm) and on the local process pool (--engine local) must give the same
# series.json, byte for byte. Needs SLURM_CONF of a running cluster (the ctest fixture).
# Usage: series_engines_test.sh TROT WORK_DIR
set -euo pipefail
trot="$1" work="$2"
rm -rf "$work"
mkdir -p "$work"
args=(series --red lua --blue chaser --matches 4 --minutes 0.5 --seed 11 --alternate-colours --threads 1)
"$trot" "${args[@]}" --engine slurm --out "$work/slurm"
"$trot" "${args[@]}" --engine local --jobs 2 --out "$work/local"
for f in series.json; do
  if ! cmp "$work/slurm/$f" "$work/local/$f"; then
    diff <(head -c 4000 "$work/slurm/$f") <(head -c 4000 "$work/local/$f") || true
    echo "series engines: $f differs between slurm and local" >&2
    exit 1
  fi
done
python3 - "$work/local/series.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["played"] == 4 and not s["failed"], s["failed"]
assert [m["a_colour"] for m in s["match_list"]] == ["red", "blue", "red", "blue"]
r = s["results"]["A"]
assert r["wins"] + r["draws"] + r["losses"] == 4
print("series engines: identical series.json,", r)
PY
for f in ball_position.png goals.png series.md; do
  [[ -s "$work/slurm/$f" ]] || { echo "series engines: no $f" >&2; exit 1; }
done
