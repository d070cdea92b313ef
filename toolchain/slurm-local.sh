#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for the series tests and for a team's lab machine:
# munged, slurmctld and slurmd with every file (munge key, slurm.conf, state, spool, logs, pid
# files) under one folder, so nothing in /etc or /var is touched and several checkouts can each
# have their own cluster (on other ports, TROT_SLURM_PORT).
#
# Usage: toolchain/slurm-local.sh start|stop|status [--dir DIR]
#   DIR: $TROT_SLURM_DIR, default /tmp/trot-slurm.
#   Slurm's commands find this cluster through SLURM_CONF=DIR/slurm.conf (start prints the line).
# Environment: TROT_SLURM_PORT (slurmctld's port, slurmd uses the next; default 6817),
#   TROT_SLURM_TIMEOUT (seconds to wait for the node to be idle, default 60).
#
# Root is not needed: as a normal user the daemons run as that user (SlurmUser and SlurmdUser),
# and jobs can only be that user's, which is all a test or a one-person lab machine needs.
set -euo pipefail

usage() {
  echo "usage: $0 start|stop|status [--dir DIR]" >&2
  exit 2
}

action="${1:-}"
[[ -n "$action" ]] || usage
shift
dir="${TROT_SLURM_DIR:-/tmp/trot-slurm}"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --dir) [[ $# -ge 2 ]] || usage; dir="$2"; shift 2 ;;
    *) usage ;;
  esac
done
mkdir -p "$dir"
dir="$(cd "$dir" && pwd)"
conf="$dir/slurm.conf"
port="${TROT_SLURM_PORT:-6817}"
timeout="${TROT_SLURM_TIMEOUT:-60}"
node="$(hostname -s)"
export SLURM_CONF="$conf"

daemons=(munged slurmctld slurmd)

pid_of() {  # the live pid of daemon $1, or nothing
  local file="$dir/run/$1.pid" pid
  [[ -s "$file" ]] || return 0
  pid="$(<"$file")"
  # The name check keeps a stale pid file that another process's pid now matches from naming it.
  if [[ "$pid" =~ ^[0-9]+$ && "$(cat "/proc/$pid/comm" 2>/dev/null)" == "$1" ]]; then
    echo "$pid"
  fi
}

running_count() {
  local count=0 d
  for d in "${daemons[@]}"; do
    [[ -z "$(pid_of "$d")" ]] || count=$((count + 1))
  done
  echo "$count"
}

node_state() {
  sinfo -h -n "$node" -o %t 2>/dev/null | head -n 1 || true
}

show_logs() {
  local log
  for log in "$dir"/log/*.log; do
    [[ -f "$log" ]] || continue
    echo "---- last lines of $log" >&2
    tail -n 20 "$log" >&2
  done
}

fail() {
  echo "slurm-local: $*" >&2
  show_logs
  exit 1
}

write_config() {
  local user cpus memory
  user="$(id -un)"
  cpus="$(nproc)"
  memory=$(($(awk '/^MemTotal:/ {print $2}' /proc/meminfo) / 1024))
  # proctrack/linuxproc and task/none need no cgroups (containers rarely give them); the node's
  # size is this machine's and config_overrides keeps slurmd from draining it when its own
  # count of sockets or threads differs from the plain CPU count given here.
  cat >"$conf" <<EOF
ClusterName=trot
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/run/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
SlurmdParameters=config_overrides
ReturnToService=2
MpiDefault=none
SlurmctldTimeout=30
SlurmdTimeout=60
MinJobAge=300
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=trot Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

start_munge() {
  # munged refuses a key that others can read, and a socket folder that others cannot enter.
  mkdir -p "$dir/munge"
  chmod 700 "$dir/munge"
  chmod 755 "$dir/run"
  if [[ ! -s "$dir/munge/munge.key" ]]; then
    mungekey --create --keyfile="$dir/munge/munge.key"
  fi
  chmod 600 "$dir/munge/munge.key"
  munged --socket="$dir/run/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/run/munged.pid" --log-file="$dir/log/munged.log" \
    --seed-file="$dir/munge/munged.seed" </dev/null >>"$dir/log/start.log" 2>&1 ||
    fail "munged did not start"
}

start_slurm() {
  # -c: a fresh controller without the jobs of an earlier run. The daemons fork into the
  # background; their output goes to files so that a caller reading ours (ctest) is not held.
  slurmctld -c -f "$conf" </dev/null >>"$dir/log/start.log" 2>&1 || fail "slurmctld did not start"
  slurmd -f "$conf" </dev/null >>"$dir/log/start.log" 2>&1 || fail "slurmd did not start"
}

wait_idle() {
  local waited=0 state="" d
  while ((waited < timeout * 2)); do
    state="$(node_state)"
    [[ "$state" != "idle" ]] || return 0
    # A daemon that died (a port in use, a bad key) will not come back: say so without waiting.
    if ((waited >= 4)); then
      for d in "${daemons[@]}"; do
        [[ -n "$(pid_of "$d")" ]] || fail "$d exited; see its log below (ports $port and $((port + 1)) in use? TROT_SLURM_PORT moves them)"
      done
    fi
    sleep 0.5
    waited=$((waited + 1))
  done
  fail "node $node not idle after ${timeout} s (sinfo says '${state:-nothing}')"
}

do_start() {
  if [[ "$(running_count)" -eq ${#daemons[@]} && "$(node_state)" =~ ^(idle|mix|alloc|comp) ]]; then
    echo "slurm-local: already running in $dir"
    echo "export SLURM_CONF=$conf"
    return 0
  fi
  do_stop >/dev/null
  for tool in munged mungekey slurmctld slurmd sinfo; do
    command -v "$tool" >/dev/null || fail "$tool not found: run toolchain/install-deps.sh (slurm-wlm, munge)"
  done
  mkdir -p "$dir/state" "$dir/spool" "$dir/run" "$dir/log"
  rm -f "$dir"/log/*.log
  write_config
  start_munge
  start_slurm
  wait_idle
  echo "slurm-local: node $node idle, partition trot ($(nproc) CPUs), files in $dir"
  echo "export SLURM_CONF=$conf"
}

do_stop() {
  local d pid pids=() waited=0
  # All at once: each takes a second or two to shut down.
  for d in "${daemons[@]}"; do
    pid="$(pid_of "$d")"
    [[ -z "$pid" ]] || pids+=("$pid")
  done
  if [[ ${#pids[@]} -gt 0 ]]; then
    kill "${pids[@]}" 2>/dev/null || true
    while ((waited < 100)); do
      for pid in "${pids[@]}"; do
        kill -0 "$pid" 2>/dev/null && break
        pid=""
      done
      [[ -n "$pid" ]] || break
      sleep 0.1
      waited=$((waited + 1))
    done
    kill -KILL "${pids[@]}" 2>/dev/null || true
  fi
  for d in "${daemons[@]}"; do rm -f "$dir/run/$d.pid"; done
  echo "slurm-local: stopped ($dir)"
}

do_status() {
  local d pid
  for d in munged slurmctld slurmd; do
    pid="$(pid_of "$d")"
    if [[ -n "$pid" ]]; then
      echo "$d: running, pid $pid"
    else
      echo "$d: not running"
    fi
  done
  if [[ "$(running_count)" -ne ${#daemons[@]} ]]; then
    return 1
  fi
  sinfo
}

case "$action" in
  start) do_start ;;
  stop) do_stop ;;
  status) do_status ;;
  *) usage ;;
esac
