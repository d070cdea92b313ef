#!/usr/bin/env bash
# The robot on a robot network, as at a competition: two network namespaces joined by a veth pair,
# the GameController at 10.0.0.1 broadcasting real version-15 packets to 10.0.255.255, the robot
# (team 4, player 2) at 10.0.4.2 running trot-firmware with the packaged robot config over the
# bridge to its hardware daemon (here `trot sim-daemon`, in the robot's namespace as on a robot).
# The robot must accept the broadcasts, answer with return packets by unicast to the
# GameController's own address, and broadcast its team messages. Needs root (ip netns); skipped
# (77) without it.
set -euo pipefail
trot="$1"
firmware="$2"
source_dir="$3"
work="$(mktemp -d)"
ns_gc="trot-gc-$$"
ns_robot="trot-robot-$$"
cleanup() {
  ip netns del "$ns_gc" 2>/dev/null || true
  ip netns del "$ns_robot" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
if ! ip netns add "$ns_gc" 2>/dev/null; then
  echo "robot network: cannot create network namespaces (needs root and iproute2); skipped"
  exit 77
fi
ip netns add "$ns_robot"
ip link add gc0 netns "$ns_gc" type veth peer name robot0 netns "$ns_robot"
ip -n "$ns_gc" addr add 10.0.0.1/16 broadcast 10.0.255.255 dev gc0
ip -n "$ns_robot" addr add 10.0.4.2/16 broadcast 10.0.255.255 dev robot0
for ns in "$ns_gc" "$ns_robot"; do
  ip -n "$ns" link set lo up
done
ip -n "$ns_gc" link set gc0 up
ip -n "$ns_robot" link set robot0 up

# The GameController: the real Ready packet of teams 4 and 0, twice a second until the robot is
# done (at most 60 s), and a listener for what comes back.
ip netns exec "$ns_gc" python3 - "$source_dir/tests/data/gamecontroller/v15_half1_ready.bin" "$work/gc.json" "$work/done" <<'PY' &
import json, os, socket, sys, time
packet = open(sys.argv[1], "rb").read()
send = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
send.setsockopt(socket.SOL_SOCKET, socket.SO_BROADCAST, 1)
send.bind(("10.0.0.1", 0))
returns = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
returns.bind(("10.0.0.1", 3939))  # the real GameController listens on its own address only
team = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
team.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
team.bind(("10.0.255.255", 10004))
for s in (returns, team):
    s.setblocking(False)
seen = {"returns": [], "team": []}
end = time.time() + 60.0
next_send = 0.0
while time.time() < end and not os.path.exists(sys.argv[3]):
    if time.time() >= next_send:
        send.sendto(packet, ("10.0.255.255", 3838))
        next_send = time.time() + 0.5
    for name, s in (("returns", returns), ("team", team)):
        try:
            data, sender = s.recvfrom(2048)
            seen[name].append({"from": sender[0], "size": len(data), "header": data[:4].decode("latin1")})
        except BlockingIOError:
            pass
    time.sleep(0.01)
json.dump(seen, open(sys.argv[2], "w"))
PY
gc_pid=$!
ip netns exec "$ns_robot" "$trot" sim-daemon --listen "unix:$work/robot.sock" --sessions 1 > "$work/daemon.out" 2>&1 &
daemon_pid=$!
sleep 0.5
ip netns exec "$ns_robot" "$firmware" --backend bridge --connect "unix:$work/robot.sock" --team 4 --player 2 \
  --cycles 250 --robot-config "$source_dir/toolchain/packaging/robot.yaml" --stats > "$work/robot.out" 2>&1 || {
  cat "$work/robot.out" "$work/daemon.out"; exit 1; }
touch "$work/done"
wait "$gc_pid"
wait "$daemon_pid" || true
python3 - "$work/gc.json" "$work/robot.out" <<'PY'
import json, re, sys
seen = json.load(open(sys.argv[1]))
out = open(sys.argv[2]).read()
stats = json.loads(re.search(r"stats: (\{.*\})", out).group(1))
accepted = stats["gamecontroller"]["accepted"]
assert accepted >= 8, ("the robot accepted too few GameController broadcasts", accepted, out[-2000:])
returns = seen["returns"]
assert len(returns) >= 3, ("no return packets by unicast to 10.0.0.1:3939", seen)
assert all(r["from"] == "10.0.4.2" and r["size"] == 32 and r["header"] == "RGrt" for r in returns), returns
team = seen["team"]
assert team and all(t["from"] == "10.0.4.2" for t in team), ("no team message on the broadcast address", seen)
print(f"robot network: {accepted} packets accepted, {len(returns)} returns by unicast, {len(team)} team messages broadcast")
PY
