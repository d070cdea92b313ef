# Shared by the hardware-in-the-loop tests: start `trot match --external N` and firmware
# processes over the bridge, each test on its own socket and UDP ports (ctest may run them in
# parallel). Sourced, not run.
set -euo pipefail
trot="$1"
read -r -a firmware <<< "$2"  # the binary, after an emulator (qemu-aarch64 -L ...) for target builds
port_base="$3"   # distinct per test: team ports port_base+1/+2, GameController port_base+10/+11
work="$(mktemp -d)"
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -CONT "$pid" 2>/dev/null || true; kill -9 "$pid" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
[[ -n "${TROT_KEEP:-}" ]] && trap - EXIT
socket="unix:$work/bridge.sock"
net_args=(--team-port-base "$port_base" --gc-port "$((port_base + 10))" --return-port "$((port_base + 11))")

start_match() {  # extra args for trot match
  "$trot" match "${net_args[@]}" --listen "$socket" --wait 60 --out "$work/out" "$@" > "$work/match.out" 2> "$work/match.err" &
  match_pid=$!
  pids+=("$match_pid")
}

start_firmware() {  # team player [extra args]
  local team="$1" player="$2"
  shift 2
  "${firmware[@]}" --backend bridge --connect "$socket" --team "$team" --player "$player" --stats \
    --human-log "$work/fw-$team-$player.log" "$@" \
    > "$work/fw-$team-$player.json" 2> "$work/fw-$team-$player.err" &
  pids+=("$!")
  last_pid=$!
}

wait_connected() {  # team player: until that firmware's handshake is done
  for _ in $(seq 600); do grep -q "bridge: connected" "$work/fw-$1-$2.log" 2>/dev/null && return 0; sleep 0.1; done
  fail "firmware $1/$2 did not connect"
}

fail() {
  echo "FAIL: $*"
  echo "--- match stderr"; grep -v '^\[' "$work/match.err" | tail -20 || true
  for f in "$work"/fw-*.err; do echo "--- $f"; grep -v 'stats:' "$f" | tail -8 || true; done
  exit 1
}

json() {  # file python-expression-on-j
  python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print($2)" "$1"
}
