#!/usr/bin/env bash
# The light drops mid-way through a sequence of the second venue's images (0.9, then 0.6, then
# 0.9 of its light): with a second colour table learnt under dim light, chosen per image by its
# mean luma with hysteresis, the ball and the beacons are still found during the drop; with the
# normal table alone the beacons are lost. Bad input is refused with the file or option named.
set -euo pipefail
trot="$1"
venue="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$trot" venue render --venue "$venue" --out "$work/normal" --seed 1 --train 24 --test 1 > /dev/null
"$trot" venue render --venue "$venue" --out "$work/dim" --seed 1 --train 24 --test 1 --light 0.5,0.7 > /dev/null
"$trot" venue render --venue "$venue" --out "$work/seq" --seed 1 --train 1 --test 300 --test-phases 0.9,0.6,0.9 > /dev/null
for t in normal dim; do
  "$trot" colortable train --images "$work/$t/train" --yuv-png -o "$work/$t.ctab" --negatives --holdout-every 0 \
    > /dev/null 2>&1
done
"$trot" venue score --table "$work/normal.ctab" --images "$work/seq/test" > "$work/one.json" 2> /dev/null
"$trot" venue score --table "$work/normal.ctab" --dim-table "$work/dim.ctab" --dim-luma-below 55 \
  --normal-luma-above 60 --switch-frames 3 --images "$work/seq/test" > "$work/switch.json" 2> /dev/null
python3 - "$work/one.json" "$work/switch.json" <<'PY'
import json, sys
one, switch = (json.load(open(p)) for p in sys.argv[1:3])
assert len(one["phases"]) == 3 and len(switch["phases"]) == 3, one.keys()
before, drop, after = switch["phases"]
assert switch["table_switches"] == 2, switch["table_switches"]
assert drop["dim_table_frames"] >= 0.9 * drop["frames"], drop
assert before["dim_table_frames"] == 0 and after["dim_table_frames"] <= 3, (before, after)
assert drop["light_min_median_max"] == [0.6, 0.6, 0.6], drop["light_min_median_max"]
for p in switch["phases"]:
    assert p["ball_recall"] >= 0.95 and p["beacon_recall"] >= 0.95, p
    assert p["false_balls_in_ball_free_frames"] == 0, p
lost = one["phases"][1]
assert lost["dim_table_frames"] == 0, lost
assert lost["beacon_recall"] < 0.5, lost["beacon_recall"]
assert lost["ball_recall"] < drop["ball_recall"] or lost["false_balls_in_ball_free_frames"] > 0, lost
PY
echo "not a colour table" > "$work/broken.ctab"
if "$trot" venue score --table "$work/normal.ctab" --dim-table "$work/broken.ctab" --dim-luma-below 55 \
  --normal-luma-above 60 --images "$work/seq/test" > /dev/null 2> "$work/bad.err"; then
  echo "a broken dim table was accepted"; exit 1
fi
grep -q "broken.ctab: offset 0: magic" "$work/bad.err"
if "$trot" venue score --table "$work/normal.ctab" --dim-table "$work/dim.ctab" --dim-luma-below 60 \
  --normal-luma-above 55 --images "$work/seq/test" > /dev/null 2> "$work/gap.err"; then
  echo "thresholds without a gap were accepted"; exit 1
fi
grep -q "dim luma" "$work/gap.err"
if "$trot" venue render --venue "$venue" --out "$work/x" --light 0.7,0.5 > /dev/null 2> "$work/light.err"; then
  echo "--light 0.7,0.5 was accepted"; exit 1
fi
grep -q "MIN (0.700000) is above MAX" "$work/light.err"
echo "venue light switch: ok"
