#!/usr/bin/env bash
# `trot drill pass` (the passing drill in the match simulator) end to end:
# - 6 passes at the learned trap: every output is written, the results add up to the passes and
#   every attempt a pass names is in trap_attempts.csv;
# - the same seed gives the same passes and results, another seed other passes;
# - trot experiment trap-replay learns from the drill's attempts and writes weights the drill loads;
# - trot experiment trap-states reads the drill beside a rail run.
set -euo pipefail
trot="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
num() { grep -o "\"$2\": *[0-9.]*" "$1/drill.json" | head -1 | sed 's/.*: *//'; }

"$trot" drill pass --passes 6 --seed 7 --out "$work/a" > /dev/null
for f in drill.json passes.csv trap_attempts.csv trap_decisions.csv; do [[ -s "$work/a/$f" ]] || fail "missing $f"; done
[[ "$(num "$work/a" passes)" == 6 ]] || fail "not 6 passes: $(cat "$work/a/drill.json")"
[[ "$(($(wc -l < "$work/a/passes.csv") - 1))" == 6 ]] || fail "passes.csv has not 6 rows"
sum="$(tr -d '\n' < "$work/a/drill.json" | grep -o '"results": *{[^}]*}' | grep -o ': *[0-9][0-9]*' | tr -d ': ' | awk '{ s += $1 } END { print s }')"
[[ "$sum" == 6 ]] || fail "the results add up to $sum"
attempts="$(($(wc -l < "$work/a/trap_attempts.csv") - 1))"
awk -F, -v n="$attempts" 'NR > 1 && ($7 >= n || ($7 < 0 && $8 != "not_handed_over")) { bad = 1 } END { exit bad }' \
  "$work/a/passes.csv" || fail "a pass names an attempt that is not there"

"$trot" drill pass --passes 6 --seed 7 --out "$work/b" > /dev/null
cmp "$work/a/passes.csv" "$work/b/passes.csv" || fail "the same seed gave other passes"
"$trot" drill pass --passes 6 --seed 8 --out "$work/c" > /dev/null
if cmp -s "$work/a/passes.csv" "$work/c/passes.csv"; then fail "seeds 7 and 8 gave the same passes"; fi

"$trot" experiment trap-replay --attempts "$work/a" --attempts "$work/c" --save-weights "$work/m.weights" > /dev/null
head -1 "$work/m.weights" | grep -q "trot-trap-weights 1" || fail "no weights file written"
"$trot" drill pass --passes 2 --seed 9 --set "behavior.trap.weights=$work/m.weights" --out "$work/d" > /dev/null
[[ "$(num "$work/d" passes)" == 2 ]] || fail "the drill with the replayed weights did not run"

"$trot" experiment trap --robots 1 --episodes 20 --seeds 1 --out "$work/rail" > /dev/null
"$trot" experiment trap-states --rail "$work/rail/episodes.csv" --matches "$work/a" --out "$work/s" > /dev/null
[[ -s "$work/s/states.png" && -s "$work/s/states.json" ]] || fail "trap-states wrote no figure"
echo "ok: 6 passes ($(grep -o '"caught": *[0-9]*' "$work/a/drill.json" | head -1)), same seed same passes, replay and states"
