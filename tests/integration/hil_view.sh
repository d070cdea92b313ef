#!/usr/bin/env bash
# Hardware in the loop with the view: a 1-vs-1 match with red 1 as a trot-firmware process over
# the bridge, both the match and the firmware serving their views. The match's page shows the
# external robot from the truth only and the in-process one with its beliefs; the firmware's page
# shows its own beliefs.
source "$(dirname "$0")/hil_common.sh" "$@" 10400
start_match --external 1 --players 1 --minutes 0.15 --seed 4 --realtime --view 127.0.0.1:0
sleep 0.2
start_firmware 1 1 --view 127.0.0.1:0; fw=$last_pid
view_of() {  # file: the URL the process printed
  for _ in $(seq 300); do
    url=$(grep -o "view on http://127.0.0.1:[0-9]*/" "$1" 2>/dev/null | head -1 | cut -d' ' -f3)
    [[ -n "$url" ]] && { echo "$url"; return 0; }
    sleep 0.1
  done
  return 1
}
match_url=$(view_of "$work/match.err") || fail "the match printed no view address"
fw_url=$(view_of "$work/fw-1-1.err") || fail "the firmware printed no view address"
python3 - "$match_url" "$fw_url" <<'PY' || fail "the views do not show the robots"
import json, sys, time, urllib.request
match_url, fw_url = sys.argv[1:]
get = lambda url: json.loads(urllib.request.urlopen(url + "api/state", timeout=5).read())
for _ in range(300):
    m, f = get(match_url), get(fw_url)
    if m.get("truth") and m["robots"][1].get("live") and f["robots"][0].get("live") and f["robots"][0]["cycle"] > 5:
        break
    time.sleep(0.1)
else:
    sys.exit(f"no live robots: {m['robots']} / {f['robots']}")
red, blue = m["robots"]
assert red["truth"]["external"] and "live" not in red, red
assert not blue["truth"]["external"] and blue["live"], blue
mine = f["robots"][0]
assert mine["believed"]["pose"] and mine["behavior"]["path"], mine
print(f"match view: red1 external (truth at {red['truth']['x']:.0f}, {red['truth']['y']:.0f}), blue1 live; "
      f"firmware view: cycle {mine['cycle']}, believed at {mine['believed']['pose']['x']:.0f}, {mine['believed']['pose']['y']:.0f}")
PY
wait "$match_pid" || fail "trot match exited with $?"
wait "$fw" || fail "the firmware exited with $?"
grep -q "final score: red" "$work/match.out" || fail "no score"
echo "ok"
