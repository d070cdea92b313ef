#!/usr/bin/env bash
# Failure injection: the GameController falls silent 3 s into a short 1-vs-1 match. Every robot
# must report the silence (gamecontroller.timeouts) and keep running to the end of the match.
set -euo pipefail
trot="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$trot" match --seed 3 --minutes 0.1 --players 1 --gc-silence-after 3 --out "$work" > "$work/stdout"
grep -q "final score: red" "$work/stdout"
[[ "$(grep -c '"timeouts": 1' "$work/summary.json")" == 2 ]] || { echo "silence not reported by both robots"; cat "$work/summary.json"; exit 1; }
# The robots kept cycling after the silence: 22 s of match at 5 ms motion steps.
[[ "$(grep -c '"motion_cycles": 44' "$work/summary.json")" == 2 ]] || { echo "a robot stopped running"; exit 1; }
