#!/usr/bin/env bash
# `trot experiment trap` (Jolly Pochie ch. 4 on the simulator's rail) end to end:
# - one robot, 400 episodes, 65,536 weights, seeds 1-2: every output is written and both seeds
#   reach 80 % over 30 episodes (seeds 1-10 all do, at 183-317 episodes);
# - seeds run in parallel give the same episodes as one after the other;
# - two robots from zero for 20 minutes: sharing experience gives more successes than not;
# - a damaged weights file is refused, naming the file and the line.
set -euo pipefail
trot="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
field() { grep -o "\"$2\": *-\?[0-9.]*" "$1/summary.json" | head -1 | sed 's/.*: *//'; }

"$trot" experiment trap --robots 1 --episodes 400 --memory 65536 --seed 1 --seeds 2 --jobs 2 --out "$work/one"
for f in episodes.csv summary.json success_rate.png outcomes.png cumulative.png; do
  [[ -s "$work/one/$f" ]] || fail "missing $f"
done
[[ "$(field "$work/one" seeds_reaching_80_percent)" == 2 ]] || fail "not both seeds reached 80 %"

"$trot" experiment trap --robots 1 --episodes 60 --seed 3 --seeds 2 --jobs 1 --out "$work/serial" > /dev/null
"$trot" experiment trap --robots 1 --episodes 60 --seed 3 --seeds 2 --jobs 2 --out "$work/parallel" > /dev/null
cmp "$work/serial/episodes.csv" "$work/parallel/episodes.csv" || fail "parallel seeds differ from serial ones"

held() { awk -F, 'NR > 1 && $6 == "held" { n++ } END { print n + 0 }' "$1/episodes.csv"; }
"$trot" experiment trap --robots 2 --share off --minutes 20 --seed 1 --seeds 2 --jobs 2 --out "$work/off" > /dev/null
"$trot" experiment trap --robots 2 --share on --minutes 20 --seed 1 --seeds 2 --jobs 2 --out "$work/on" > /dev/null
off="$(held "$work/off")"; on="$(held "$work/on")"
[[ "$on" -gt "$off" ]] || fail "sharing: $on successes, without: $off"

"$trot" experiment trap --robots 1 --episodes 20 --seeds 1 --save-weights --out "$work/w" > /dev/null
weights="$work/w/final_seed1_setup0_robot0.weights"
sed -i '20s/.*/0.5/' "$weights"
if "$trot" experiment trap --robots 1 --episodes 5 --load-weights "$weights" > "$work/bad.txt" 2>&1; then
  fail "a damaged weights file was loaded"
fi
grep -q "$weights:[0-9]*: checksum" "$work/bad.txt" || fail "no file:line in: $(cat "$work/bad.txt")"
echo "ok: both seeds at 80 %, parallel = serial, sharing $on against $off successes, bad weights refused"
