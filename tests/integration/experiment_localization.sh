#!/usr/bin/env bash
# One robot with the whole firmware (vision, world model, behaviour, motion) in the simulator:
# `trot experiment localization` must write its outputs, and the figures that hold today must
# hold with margins that do not depend on fine details of the renderer or vision. Three seeds,
# 60 s and 2 kidnaps each (about a second of wall time each):
# - ball error while seen within 2 m: median <= 100 mm on every seed (the seeds read 34-66 mm);
# - self-localisation: the mean over the seeds of the median position error <= 100 mm and of
#   the median heading error <= 5 deg (they read 24 mm and 0.7 deg);
# - at least 5 of the 6 kidnaps are recovered (error under 200 mm for 1 s) within 5 s
#   (all 6 are).
# The margins are wide on purpose: the figures themselves are in worldmodel/README.md.
set -euo pipefail
trot="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; for s in 1 2 3; do echo "--- seed $s"; cat "$work/s$s/figures.txt" 2>/dev/null || true; done; exit 1; }
le() { awk -v v="$1" -v b="$2" 'BEGIN { exit !(v != "" && v != "nan" && v + 0 <= b + 0) }'; }
posSum=0; headSum=0; recovered=0
for s in 1 2 3; do
  out="$work/s$s"
  "$trot" experiment localization --seed "$s" --seconds 60 --kidnaps 2 --out "$out" > "$out.stdout"
  for f in localization.csv localization.png figures.txt; do
    [[ -s "$out/$f" ]] || fail "seed $s: missing $f"
  done
  fig() { awk -v k="$1" '$1 == k { print $2 }' "$out/figures.txt"; }
  ball="$(fig ball_rel_err_median_mm)"; counted="$(fig ball_counted_cycles)"
  le "$ball" 100 || fail "seed $s: ball_rel_err_median_mm = $ball, expected <= 100"
  le 100 "$counted" || fail "seed $s: ball_counted_cycles = $counted, expected >= 100"
  posSum="$(awk -v a="$posSum" -v b="$(fig pos_err_median_mm)" 'BEGIN { print a + b }')"
  headSum="$(awk -v a="$headSum" -v b="$(fig heading_err_median_deg)" 'BEGIN { print a + b }')"
  recovered=$((recovered + $(awk '$1 ~ /^kidnap[0-9]+_recovery_s$/ && $2 >= 0 && $2 <= 5 { n++ } END { print n + 0 }' "$out/figures.txt")))
  echo "seed $s: ball median $ball mm ($counted cycles), pos median $(fig pos_err_median_mm) mm, heading median $(fig heading_err_median_deg) deg"
done
pos="$(awk -v a="$posSum" 'BEGIN { print a / 3 }')"; head="$(awk -v a="$headSum" 'BEGIN { print a / 3 }')"
le "$pos" 100 || fail "mean median position error $pos mm, expected <= 100"
le "$head" 5 || fail "mean median heading error $head deg, expected <= 5"
[[ "$recovered" -ge 5 ]] || fail "$recovered of 6 kidnaps recovered within 5 s, expected >= 5"
echo "ok: mean median position error $pos mm, heading $head deg, $recovered of 6 kidnaps recovered within 5 s"
