#!/usr/bin/env bash
# A short match twice with one seed, once with the per-robot phase on one thread and once on two:
# summary.json must be identical except realtime_factor (wall-clock), and the outputs must all be
# there. Hot reload is off so that an edit to the Lua folder during the test cannot differ the runs.
set -euo pipefail
trot="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
threads_a=1
threads_b=2
for run in a b; do
  threads="threads_$run"
  "$trot" match --seed 7 --minutes 0.4 --threads "${!threads}" --set behavior.lua.hot_reload=false --out "$work/$run" > "$work/$run.stdout"
  for f in summary.json field.png heatmap.png track.csv red1.log timing.json; do
    [[ -s "$work/$run/$f" ]] || { echo "missing $run/$f"; exit 1; }
  done
done
grep -q "final score: red" "$work/a.stdout"
grep -q '"threads": 2' "$work/b/timing.json"
diff <(grep -v realtime_factor "$work/a/summary.json") <(grep -v realtime_factor "$work/b/summary.json")
# Self-localisation during play is in the summary, for both teams, and is sane: the robots know
# where they are (a frame or sign mistake would put them metres off).
python3 - "$work/a/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
for team in ("red", "blue"):
    loc = s["localization"][team]
    assert loc["samples"] > 0, (team, loc)
    assert loc["mean_mm"] < 400 and loc["heading_mean_deg"] < 15, (team, loc)
assert all("localization" in r for r in s["robots"])
print("localization during play:", s["localization"])
# The rules of a real game: the whistle starts play at both kick-offs well before the 15 s of Set
# after it end, and both teams keep within their message budget.
w = s["whistle"]
assert w["kickoff_whistles"] == 2 and 0.0 < w["median_first_step_s"] < 1.5, w
for team in ("red", "blue"):
    b = s["message_budget"][team]
    assert not b["over_budget"] and b["sent"] > 0, (team, b)
print("whistle to first step:", w["median_first_step_s"], "s; messages:", s["message_budget"])
PY
