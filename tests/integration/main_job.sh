#!/usr/bin/env bash
# The main job exactly as ./run.sh runs it (the default match), from a folder that is not the
# source tree: it must finish, print the score and write its outputs. This is the run that once
# crashed on a camera ray grazing the horizon.
set -euo pipefail
trot="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
cd "$out"
"$trot" match --out "$out/match" > "$out/stdout.txt" 2> "$out/stderr.txt" || {
  echo "trot match failed (exit $?)"; tail -20 "$out/stderr.txt"; exit 1; }
grep -q "final score" "$out/stdout.txt" || { echo "no score printed"; cat "$out/stdout.txt"; exit 1; }
for f in summary.json field.png heatmap.png; do
  [[ -s "$out/match/$f" ]] || { echo "missing $f"; exit 1; }
done
echo "main job: $(grep 'final score' "$out/stdout.txt")"
