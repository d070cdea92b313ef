#!/usr/bin/env bash
# The two papers' experiments, small: each writes its table (Markdown and JSON), its picture and
# its command, with the counts the table promises.
# Usage: experiments_test.sh TROT WORK_DIR
set -euo pipefail
trot="$1" work="$2"
rm -rf "$work"
"$trot" experiment positioning --seconds 4 --jobs 2 --out "$work/positioning"
"$trot" experiment strategies --games 1 --minutes 0.1 --jobs 2 --out "$work/strategies"
for f in positioning/table.md positioning/table.json positioning/coverage.png positioning/command.txt \
         strategies/tables.md strategies/tables.json strategies/figure2.png strategies/command.txt; do
  [[ -s "$work/$f" ]] || { echo "experiments: no $f" >&2; exit 1; }
done
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
p = json.load(open(f"{w}/positioning/table.json"))
assert p["of"] == 50 and sum(len(s["trials"]) for s in p["sets"]) == 50
assert 0 <= p["good"] <= 50 and len(p["all_placing"]["trials"]) == 10
s = json.load(open(f"{w}/strategies/tables.json"))
for c in ("control", "offensive", "hold"):
    assert s["ours"][c]["games"] == 1, c
    w_ = s["ours"][c]["wins"]
    assert w_["red"] + w_["blue"] + w_["draw"] == 1, c
    assert len(s["ours"][c]["ball_bins"]) == 10
assert s["paper"]["control"]["wins"]["red"] == 4
print("experiments: positioning", p["good"], "of 50 good; strategies tables complete")
PY
