#!/usr/bin/env bash
# Hardware in the loop, failure injection (PX4's `failure`): a trot-firmware process over the
# bridge (red 2) suffers, one after the other, a dark camera, a frozen camera, a noisy camera, a
# stuck knee, a fall, total team-message loss and GameController silence. It must report each
# one (health and gamecontroller stats, warnings in its log) and keep running to full time.
source "$(dirname "$0")/hil_common.sh" "$@" 10340
# Team silence is reported after health.team_silence_s (15 s) without a teammate: the loss lasts 20 s.
start_match --external 1 --players 2 --minutes 0.9 --seed 7 \
  --failure camera-off:red2@10-13 --failure camera-stuck:red2@14-17 --failure camera-noisy:red2@18-21 \
  --failure joint-stuck=lf_knee:red2@22-27 --failure fall:red2@28-31 --failure team-loss=1@32-52 --failure gc-silence@55
sleep 0.2
start_firmware 1 2 --set gamecontroller.half_s=27; robot=$last_pid
wait "$match_pid" || fail "trot match exited with $?"
wait "$robot" || fail "the firmware exited with $?"
fw="$work/fw-1-2.json"
summary="$work/out/summary.json"
for fault in camera_dark camera_frozen camera_noisy joint_stuck fallen team_silent; do
  [[ "$(json "$fw" "j['health']['$fault']['started']")" -ge 1 ]] || fail "$fault was not reported"
  grep -q "health: $fault" "$work/fw-1-2.log" || fail "$fault not in the firmware's log"
done
[[ "$(json "$fw" "j['gamecontroller']['timeouts']")" -ge 1 ]] || fail "GameController silence was not reported"
[[ "$(json "$fw" "j['health']['gamecontroller_silent']['started']")" -ge 1 ]] || fail "GameController silence not in health"
# It kept running: one cognition cycle per simulated frame, to the end of the match.
frames="$(json "$summary" "[r for r in j['robots'] if r['external']][0]['frames_rendered']")"
cycles="$(json "$fw" "j['loops']['cognition']['cycles']")"
[[ "$cycles" -ge $((frames - 1)) ]] || fail "firmware ran $cycles cognition cycles for $frames frames"
[[ "$(json "$fw" "j['backend_failure']")" == "" ]] || fail "bridge failure"
echo "ok: $cycles cycles; health $(json "$fw" "{k: v['started'] for k, v in j['health'].items()}")"
