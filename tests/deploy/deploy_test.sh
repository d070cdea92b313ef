#!/usr/bin/env bash
# Deploy test against a stand-in robot: Debian's sshd on a loopback port with a key made for
# the test, the robot's root a temporary folder, the deployed aarch64 firmware run there under
# qemu-user in sim-bridge mode: its hardware daemon is `trot sim-daemon` (a simulated body over
# the bridge protocol, which takes the firmware back after every restart). Steps: refusal of an untested build, dry run, full deploy (firmware starts and
# reports the deployed commit), --lua-only (the running firmware hot-reloads; latency
# measured), --config-only (restart with the new config), second full deploy, --rollback.
#
#   deploy_test.sh TROT BUILD_DIR SOURCE_DIR EMULATOR...
# TROT: the host `trot` CLI; BUILD_DIR: the robot build with trot_*.deb and test-results.
set -euo pipefail
trot="$1"
build="$2"
source_dir="$3"
shift 3
emulator=("$@")

fail() { echo "deploy_test: FAIL: $*" >&2; exit 1; }
[[ -x "$trot" ]] || fail "no host trot CLI at $trot (build the host preset first)"
"$trot" deploy --help >/dev/null || fail "$trot has no deploy command"
ls "$build"/trot_*.deb >/dev/null 2>&1 || fail "no package in $build (--target package)"
command -v /usr/sbin/sshd >/dev/null || fail "sshd missing (Debian package openssh-server)"
command -v rsync >/dev/null || fail "rsync missing"

work="$(mktemp -d /tmp/trot-deploy-test.XXXXXX)"
robot="$work/robot"
sshd_pid=""
daemon_pid=""
cleanup() {
  if [[ -f "$robot/run/trot.pid" ]]; then kill "$(cat "$robot/run/trot.pid")" 2>/dev/null || true; fi
  [[ -n "$sshd_pid" ]] && kill "$sshd_pid" 2>/dev/null || true
  [[ -n "$daemon_pid" ]] && kill "$daemon_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
mkdir -p "$robot/run" "$robot/var/log" "$work/ssh"

# --- the stand-in robot's sshd -------------------------------------------------------------
ssh-keygen -q -t ed25519 -N '' -f "$work/ssh/host_key"
ssh-keygen -q -t ed25519 -N '' -f "$work/ssh/client_key"
cp "$work/ssh/client_key.pub" "$work/ssh/authorized_keys"
chmod 600 "$work/ssh/authorized_keys"
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
cat >"$work/ssh/sshd_config" <<EOF
Port $port
ListenAddress 127.0.0.1
HostKey $work/ssh/host_key
AuthorizedKeysFile $work/ssh/authorized_keys
PidFile $work/ssh/sshd.pid
PasswordAuthentication no
KbdInteractiveAuthentication no
PermitRootLogin prohibit-password
StrictModes no
UsePAM no
Subsystem sftp internal-sftp
EOF
mkdir -p /run/sshd 2>/dev/null || true
/usr/sbin/sshd -D -e -f "$work/ssh/sshd_config" 2>"$work/sshd.log" &
sshd_pid=$!
user="$(id -un)"
deploy=("$trot" deploy "$user@127.0.0.1" --port "$port" -i "$work/ssh/client_key"
        -o StrictHostKeyChecking=no -o "UserKnownHostsFile=$work/ssh/known_hosts" -o LogLevel=ERROR
        --root "$robot" --restart "sh $robot/restart.sh")
for _ in $(seq 50); do
  ssh -p "$port" -i "$work/ssh/client_key" -o BatchMode=yes -o StrictHostKeyChecking=no \
      -o "UserKnownHostsFile=$work/ssh/known_hosts" -o LogLevel=ERROR "$user@127.0.0.1" true 2>/dev/null && break
  sleep 0.2
done

# The stand-in robot's hardware daemon: a simulated body served over the bridge.
"$trot" sim-daemon --listen "unix:$work/daemon.sock" >"$work/daemon.log" 2>&1 &
daemon_pid=$!

# The stand-in robot's service manager: what systemd's `restart trot` does on a robot. The
# firmware and its data come from the deployed package under the robot's root. Under qemu-user
# the robot's CPU is emulated many times slower than a robot's: a hot reload of the whole
# behaviour folder does not fit the reload budget a robot has (behavior.lua.reload_wall_us), so
# the stand-in gets a larger one; the budget itself is tested natively.
reload_budget=""
[[ ${#emulator[@]} -gt 0 ]] && reload_budget="--set behavior.lua.reload_wall_us=2000000"
cat >"$robot/restart.sh" <<EOF
#!/bin/sh
r="$robot"
if [ -f "\$r/run/trot.pid" ]; then kill "\$(cat "\$r/run/trot.pid")" 2>/dev/null; sleep 0.5; fi
TROT_DATA_DIR="\$r/usr/share/trot/data" nohup ${emulator[*]} "\$r/usr/bin/trot-firmware" --backend bridge --connect "unix:$work/daemon.sock" \
  --robot-config "\$r/etc/trot/robot.yaml" --behaviors "\$r/usr/share/trot/behaviors" $reload_budget \
  >>"\$r/var/log/trot.log" 2>&1 </dev/null &
echo \$! > "\$r/run/trot.pid"
EOF

wait_log() {  # wait_log PATTERN SECONDS: true once the firmware log matches
  local deadline=$(( $(date +%s) + $2 ))
  while (( $(date +%s) < deadline )); do
    grep -q "$1" "$robot/var/log/trot.log" 2>/dev/null && return 0
    sleep 0.05
  done
  return 1
}

# --- test records ---------------------------------------------------------------------------
# The deploy command reads <build-dir>/test-results. This test checks how deploy treats a
# record, not whether the unit tests passed (cross-test.sh reports that), so it gives the
# package two records of its own: one that passed and one that failed.
package="$(ls -t "$build"/trot_*.deb | head -1)"
commit="$(sed -n 's/.*gitCommit() { return "\([^"]*\)".*/\1/p' "$build/toolchain/version.cpp")"
good="$work/good-build"
bad="$work/bad-build"
mkdir -p "$good" "$bad"
cp "$package" "$good/"
cp "$package" "$bad/"
printf 'result=passed\ncommit=%s\ntests=1\nfailed=0\n' "$commit" >"$good/test-results"
printf 'result=failed\ncommit=%s\ntests=1\nfailed=1\n' "$commit" >"$bad/test-results"
build="$good"

# --- a build whose tests failed is refused --------------------------------------------------
if "${deploy[@]}" --build-dir "$bad" >"$work/out" 2>&1; then fail "deployed a build whose tests failed"; fi
grep -q "refusing to deploy: the tests of this build failed" "$work/out" || { cat "$work/out"; fail "no clear refusal"; }
"${deploy[@]}" --build-dir "$bad" --force --dry-run >"$work/out" 2>&1 || { cat "$work/out"; fail "--force --dry-run"; }
echo "deploy_test: refuses a failed build; --force overrides: ok"

# --- dry run changes nothing ----------------------------------------------------------------
"${deploy[@]}" --build-dir "$build" --dry-run | tee "$work/out"
grep -q "dry run: would copy" "$work/out" || fail "dry run did not say what it would do"
[[ ! -e "$robot/var/lib/trot" ]] || fail "dry run changed the robot"

# --- full deploy ----------------------------------------------------------------------------
"${deploy[@]}" --build-dir "$build"
grep -qx "commit=$commit" "$robot/var/lib/trot/version" || fail "version file lacks commit=$commit"
[[ -x "$robot/usr/bin/trot-firmware" ]] || fail "firmware not installed"
wait_log "trot-firmware .*(git $commit)" 60 || { cat "$robot/var/log/trot.log"; fail "deployed firmware did not start"; }
wait_log "bridge: connected to unix:" 60 || { cat "$robot/var/log/trot.log" "$work/daemon.log"; fail "deployed firmware did not connect to its hardware daemon"; }
echo "deploy_test: full deploy: firmware (git $commit) running under ${emulator[0]}: ok"
rss_kb=$(awk '/VmHWM/ {print $2}' "/proc/$(cat "$robot/run/trot.pid")/status")
echo "deploy_test: firmware peak RSS under qemu: $rss_kb kB"

# --- --lua-only: the running firmware reloads without a restart -----------------------------
lua="$work/lua"
cp -r "$source_dir/behaviors/lua" "$lua"
main_lua="$lua/main.lua"
[[ -f "$main_lua" ]] || main_lua="$(find "$lua" -name '*.lua' | head -1)"
if grep -q "lua: reloaded" "$source_dir"/behaviors/src/*.cpp 2>/dev/null; then
  pid_before="$(cat "$robot/run/trot.pid")"
  before=$(grep -c "lua: reloaded" "$robot/var/log/trot.log" || true)
  printf '\n-- deploy_test edit %s\n' "$(date +%s%N)" >>"$main_lua"
  "${deploy[@]}" --lua-only --lua-dir "$lua" --dry-run | tee "$work/out"
  grep -q "main.lua\|\.lua" "$work/out" || fail "--lua-only --dry-run did not list the edited file"
  t_start=$(date +%s%N)
  "${deploy[@]}" --lua-only --lua-dir "$lua"
  deadline=$(( $(date +%s) + 30 ))
  while (( $(grep -c "lua: reloaded" "$robot/var/log/trot.log" || true) <= before )); do
    (( $(date +%s) < deadline )) || { tail -20 "$robot/var/log/trot.log"; fail "firmware did not reload the edited Lua"; }
    sleep 0.02
  done
  t_end=$(date +%s%N)
  [[ "$(cat "$robot/run/trot.pid")" == "$pid_before" ]] || fail "--lua-only restarted the firmware"
  grep "lua: reloaded" "$robot/var/log/trot.log" | tail -1
  echo "deploy_test: --lua-only: command to reloaded behaviour: $(( (t_end - t_start) / 1000000 )) ms"
else
  "${deploy[@]}" --lua-only --lua-dir "$lua"
  echo "deploy_test: --lua-only synced; OPEN: this firmware has no Lua hot reload to observe"
fi

# --- --config-only --------------------------------------------------------------------------
printf 'log:\n  level: debug\n' >"$work/robot.yaml"
pid_before="$(cat "$robot/run/trot.pid")"
"${deploy[@]}" --config-only --config "$work/robot.yaml"
grep -q "level: debug" "$robot/etc/trot/robot.yaml" || fail "config not synced"
[[ "$(cat "$robot/run/trot.pid")" != "$pid_before" ]] || fail "--config-only did not restart the firmware"
echo "deploy_test: --config-only: ok"

# --- second version, then roll back ---------------------------------------------------------
# Version B: the same package re-versioned, so the rollback has something to undo.
repack="$work/repack"
dpkg-deb -R "$(ls -t "$build"/trot_*.deb | head -1)" "$repack"
version_a="$(sed -n 's/^Version: //p' "$repack/DEBIAN/control")"
version_b="${version_a}.b"
sed -i "s/^Version: .*/Version: $version_b/" "$repack/DEBIAN/control"
echo "version B marker" >"$repack/usr/share/trot/version-b"
dpkg-deb -b --root-owner-group "$repack" "$work/trot_b.deb" >/dev/null
"${deploy[@]}" --package "$work/trot_b.deb" --force
grep -qx "package=$version_b" "$robot/var/lib/trot/version" || fail "version B not recorded"
"${deploy[@]}" --rollback
grep -qx "package=$version_a" "$robot/var/lib/trot/version" || fail "rollback did not restore version A"
grep -qx "commit=$commit" "$robot/var/lib/trot/version" || fail "rollback lost the commit"
grep -qx "package=$version_b" "$robot/var/lib/trot/version.previous" || fail "rollback did not keep B as previous"
kill -0 "$(cat "$robot/run/trot.pid")" 2>/dev/null || fail "firmware not running after rollback"
echo "deploy_test: rollback to $version_a: ok"
echo "deploy_test: PASS"
