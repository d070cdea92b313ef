#!/usr/bin/env bash
# trot log show: a short lockstep run's log printed as JSON lines, filtered by representation and
# cycle range; a representation the format does not know is refused with the known names.
set -euo pipefail
trot="$1"
firmware="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$firmware" --backend sim --lockstep --seed 2 --cycles 40 --log "$work/run.log" > "$work/firmware.out" 2>&1
"$trot" log show "$work/run.log" --only GameState,RobotPose --from 5 --to 9 > "$work/show.jsonl"
python3 - "$work/show.jsonl" <<'PY'
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
header, cycles = lines[0], lines[1:]
assert header["header"]["seed"] == 2 and header["header"]["backend"] == "sim", header
assert [c["cycle"] for c in cycles] == [5, 6, 7, 8, 9], [c["cycle"] for c in cycles]
for c in cycles:
    assert set(c) == {"cycle", "GameState", "RobotPose"}, sorted(c)
    assert c["GameState"]["state"] in range(6), c["GameState"]
    pose = c["RobotPose"]["pose"]
    assert set(pose) == {"x", "y", "theta"} and abs(pose["x"]) < 4000, pose
PY
# Every cycle, every representation: 40 cycles and the camera image without its pixels.
"$trot" log show "$work/run.log" > "$work/all.jsonl"
[[ $(wc -l < "$work/all.jsonl") -eq 41 ]] || { echo "expected 41 lines"; exit 1; }
python3 - "$work/all.jsonl" <<'PY'
import json, sys
last = json.loads(open(sys.argv[1]).readlines()[-1])
assert last["CameraImage"]["width"] == 208 and "MotionRequest" in last, sorted(last)
PY
if "$trot" log show "$work/run.log" --only RobotPoze > "$work/bad.out" 2> "$work/bad.err"; then
  echo "an unknown representation was accepted"; exit 1
fi
grep -q "RobotPoze: no such representation" "$work/bad.err"
grep -q "RobotPose" "$work/bad.err"
echo "log show: ok"
