#!/usr/bin/env bash
# Hardware in the loop: of three firmware processes, one is killed (SIGKILL) and one is frozen
# (SIGSTOP: silent, connection still open) midway. The simulator must notice both with a clear
# message, remove them, and finish the match with the third; nothing hangs.
source "$(dirname "$0")/hil_common.sh" "$@" 10320
start_match --external 3 --players 2 --minutes 0.5 --seed 6 --bridge-timeout-ms 1000
sleep 0.2
start_firmware 1 1; killed=$last_pid
start_firmware 1 2; frozen=$last_pid
start_firmware 2 2; survivor=$last_pid
# Midway: once all three play, give them a few seconds of match.
wait_connected 1 1; wait_connected 1 2; wait_connected 2 2
sleep 1
kill -9 "$killed"
kill -STOP "$frozen"
wait "$match_pid" || fail "trot match exited with $?"
kill -CONT "$frozen"
wait "$survivor" || fail "the surviving firmware exited with $?"
set +e; wait "$frozen"; frozen_rc=$?; set -e
summary="$work/out/summary.json"
grep -q "final score: red" "$work/match.out" || fail "no score"
grep -q "red 1 disconnected" "$work/match.err" || fail "the killed robot was not reported"
grep -q "red 2 went silent" "$work/match.err" || fail "the frozen robot was not reported"
[[ "$(json "$summary" "len(j['removed'])")" == 2 ]] || fail "summary does not list two removed robots"
[[ "$(json "$summary" "sorted((r['team'], r['player']) for r in j['removed'])")" == "[('red', 1), ('red', 2)]" ]] || fail "wrong robots removed"
# The match went on to full time after the removal.
[[ "$(json "$summary" "j['sim_time_s'] > 5 + min(r['time_s'] for r in j['removed'])")" == True ]] || fail "match did not go on"
# The frozen firmware, once thawed, says it was removed and exits non-zero.
[[ "$frozen_rc" == 3 ]] || fail "frozen firmware exited $frozen_rc, expected 3"
grep -q "removed this robot" "$work/fw-1-2.err" || fail "the frozen firmware did not say it was removed"
echo "ok: $(json "$summary" "j['removed']")"
