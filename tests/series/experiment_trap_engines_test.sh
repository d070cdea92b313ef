#!/usr/bin/env bash
# `trot experiment trap` with its seeds as tasks of the series engine: 2 seeds of two robots
# sharing experience, run as processes (--engine local) or as one Slurm job array (--engine
# slurm), must give the same episodes.csv, byte for byte, and the same summary.json but for the
# wall times, as the same seeds run in threads; each seed's outputs are in seeds/NNN.
# Usage: experiment_trap_engines_test.sh TROT WORK_DIR local|slurm (slurm: SLURM_CONF of a running cluster)
set -euo pipefail
trot="$1" work="$2" engine="$3"
rm -rf "$work"
mkdir -p "$work"
args=(experiment trap --robots 2 --share on --episodes 120 --seed 4 --seeds 2 --jobs 2)
"$trot" "${args[@]}" --out "$work/threads" > /dev/null
"$trot" "${args[@]}" --engine "$engine" --out "$work/$engine" > /dev/null
cmp "$work/threads/episodes.csv" "$work/$engine/episodes.csv" || { echo "episodes differ ($engine)" >&2; exit 1; }
for f in seeds/000/episodes.csv seeds/001/summary.json success_rate.png outcomes.png cumulative.png; do
  [[ -s "$work/$engine/$f" ]] || { echo "no $f ($engine)" >&2; exit 1; }
done
python3 - "$work/threads/summary.json" "$work/$engine/summary.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for s in (a, b):
    s.pop("wall_s")
    for seed in s["seeds"]:
        seed.pop("wall_s")
        seed["robot_minutes"] = round(seed["robot_minutes"], 9)
    s["robot_minutes_total"] = round(s["robot_minutes_total"], 9)
assert a == b, (a, b)
assert [s["seed"] for s in b["seeds"]] == [4, 5] and all(s["held"] > 0 for s in b["seeds"]), b["seeds"]
print("experiment trap engines: the same seeds as in threads,", [(s["seed"], s["held"], s["episodes"]) for s in b["seeds"]])
PY
