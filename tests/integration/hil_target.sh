#!/usr/bin/env bash
# Hardware in the loop with the robot's own binary: the cross-built (aarch64 or armhf)
# trot-firmware runs under qemu-user as red 2 over the bridge against the host simulator, in a
# short 2-vs-2 match with the other robots in-process. Prints the target firmware's cycle times.
source "$(dirname "$0")/hil_common.sh" "$@" 10360
start_match --external 1 --players 2 --minutes 0.1 --seed 8 --bridge-timeout-ms 10000
sleep 0.2
start_firmware 1 2 --silence-timeout-ms 20000 --set gamecontroller.half_s=3; robot=$last_pid
# Peak resident memory of the firmware process (under qemu-user this includes qemu itself).
peak_kb=0
while kill -0 "$match_pid" 2>/dev/null; do
  hwm="$(awk '/VmHWM/ {print $2}' "/proc/$robot/status" 2>/dev/null || true)"
  [[ -n "$hwm" && "$hwm" -gt "$peak_kb" ]] && peak_kb=$hwm
  sleep 0.2
done
wait "$match_pid" || fail "trot match exited with $?"
wait "$robot" || fail "the target firmware exited with $?"
fw="$work/fw-1-2.json"
summary="$work/out/summary.json"
grep -q "final score: red" "$work/match.out" || fail "no score"
[[ "$(json "$summary" "len(j['removed'])")" == 0 ]] || fail "the target robot was removed"
[[ "$(json "$fw" "j['loops']['cognition']['cycles']")" -ge 540 ]] || fail "too few cognition cycles"
[[ "$(json "$fw" "j['gamecontroller']['accepted']")" -ge 20 ]] || fail "no GameController data over UDP"
[[ "$(json "$fw" "j['team_receiver']['accepted']")" -ge 1 ]] || fail "no team messages from the teammate"
[[ "$(json "$fw" "j['backend_failure']")" == "" ]] || fail "bridge failure"
echo "ok: target firmware cognition p50 $(json "$fw" "j['loops']['cognition']['cycle_us_p50']") us, p99 $(json "$fw" "j['loops']['cognition']['cycle_us_p99']") us, motion p50 $(json "$fw" "j['loops']['motion']['cycle_us_p50']") us under qemu; peak RSS $peak_kb kB; match $(grep -o '[0-9.]*x real time' "$work/match.out")"
