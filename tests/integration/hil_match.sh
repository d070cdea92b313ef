#!/usr/bin/env bash
# Hardware in the loop: two trot-firmware processes (red 2 and blue 1) play a short 2-vs-2
# match against the simulator over the bridge, the other two robots in-process. Team messages
# cross between processes over real UDP with 30 % loss and 120 ms latency, within the
# GameController's message budget (the match's share of 1,200); GameController data and return
# data go over UDP too.
source "$(dirname "$0")/hil_common.sh" "$@" 10300
start_match --external 2 --players 2 --minutes 0.3 --seed 5 --team-loss 0.3 --team-latency-ms 120
sleep 0.2
# The external robots plan their messages over the match's halves, as the in-process ones do.
start_firmware 1 2 --set gamecontroller.half_s=9; red=$last_pid
start_firmware 2 1 --set gamecontroller.half_s=9; blue=$last_pid
wait "$match_pid" || fail "trot match exited with $?"
wait "$red" || fail "red 2 firmware exited with $?"
wait "$blue" || fail "blue 1 firmware exited with $?"
grep -q "final score: red" "$work/match.out" || fail "no score"
summary="$work/out/summary.json"
[[ "$(json "$summary" "j['external_robots']")" == 2 ]] || fail "not two external robots"
[[ "$(json "$summary" "len(j['removed'])")" == 0 ]] || fail "a robot was removed"
[[ "$(json "$summary" "sum(1 for r in j['robots'] if r['external'])")" == 2 ]] || fail "summary does not mark the external robots"
for fw in "$work/fw-1-2.json" "$work/fw-2-1.json"; do
  # 34 s of simulated time at 40 ms frames: the firmware ran every frame the simulator sent.
  [[ "$(json "$fw" "j['loops']['cognition']['cycles']")" -ge 800 ]] || fail "$fw: too few cognition cycles"
  [[ "$(json "$fw" "j['gamecontroller']['accepted']")" -ge 40 ]] || fail "$fw: GameController data not received over UDP"
  [[ "$(json "$fw" "j['team_receiver']['accepted']")" -ge 2 ]] || fail "$fw: no team messages from its in-process teammate"
  # The referee's whistle reached it as sound over the bridge and started its play in Set.
  [[ "$(json "$fw" "j['gamecontroller']['whistle_starts']")" -ge 1 ]] || fail "$fw: never started on the whistle"
  [[ "$(json "$fw" "j['backend_failure']")" == "" ]] || fail "$fw: bridge failure"
done
# Loss happened, the teams kept within their budgets, and GameController return data arrived
# from all four robots (about 1 Hz each).
[[ "$(json "$summary" "j['team_messages_lost']")" -ge 1 ]] || fail "no team message was dropped at 30 % loss"
for team in red blue; do
  [[ "$(json "$summary" "j['message_budget']['$team']['over_budget']")" == False ]] || fail "$team over its message budget"
  [[ "$(json "$summary" "j['message_budget']['$team']['sent']")" -ge 4 ]] || fail "$team sent too few team messages"
done
[[ "$(json "$summary" "j['gamecontroller_returns']")" -ge 100 ]] || fail "too little return data"
echo "ok: $(json "$summary" "j['score']"), lost $(json "$summary" "j['team_messages_lost']"), delivered $(json "$summary" "j['team_messages_delivered']")"
