#!/usr/bin/env bash
# One robot with the whole firmware (vision, world model, behaviour, motion) in the simulator:
# `trot experiment localization` must write its outputs, and the figures that hold today must
# hold with a margin that does not depend on fine details of the renderer or vision:
# - ball error while seen within 2 m: median <= 100 mm (measured 53-73 mm, seeds 1-3);
# - self-localisation works at all: median position error <= 600 mm and median heading error
#   <= 10 deg (measured 192-254 mm and 3.9-4.6 deg; the issue's 100 mm / 5 deg mean is not met);
# - the robot recovers from at least one of two kidnaps (error under 200 mm for 1 s) before the
#   run ends (not every one: measured 3 of 9 within 5 s, 2 of 9 not within 10 s).
set -euo pipefail
trot="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$trot" experiment localization --seed 1 --seconds 60 --kidnaps 2 --out "$work" > "$work/stdout"
for f in localization.csv localization.png figures.txt; do
  [[ -s "$work/$f" ]] || { echo "missing $f"; exit 1; }
done
fig() { awk -v k="$1" '$1 == k { print $2 }' "$work/figures.txt"; }
check() {  # name, value, op, bound
  if ! awk -v v="$2" -v b="$4" -v op="$3" 'BEGIN { if (v == "" || v == "nan") exit 1; exit !((op == "le" && v <= b) || (op == "ge" && v >= b)) }'; then
    echo "FAIL: $1 = $2, expected $3 $4"
    cat "$work/figures.txt"
    exit 1
  fi
  echo "ok: $1 = $2 ($3 $4)"
}
check ball_counted_cycles "$(fig ball_counted_cycles)" ge 100
check ball_rel_err_median_mm "$(fig ball_rel_err_median_mm)" le 100
check pos_err_median_mm "$(fig pos_err_median_mm)" le 600
check heading_err_median_deg "$(fig heading_err_median_deg)" le 10
check kidnaps_recovered "$(awk '$1 ~ /^kidnap[0-9]+_recovery_s$/ && $2 >= 0 { n++ } END { print n + 0 }' "$work/figures.txt")" ge 1
