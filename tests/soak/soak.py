#!/usr/bin/env python3
"""The soak test: trot-firmware in real time on the sim backend, its behaviour folder swapped every
few seconds between good code and the hostile scripts of tests/soak/hostile/, while a flood of
UDP datagrams (garbage, and GameController packets from a spoofed source with stale numbers) hits
its GameController and team ports. It passes when

  - the process lives to the end and stops on SIGINT (the liveness watchdog never fired),
  - resident memory after the warm-up grows by less than --max-growth-kib (compared at the end of
    stretches of good code, when no attack holds a heap),
  - no cognition cycle took longer than its liveness bound and no Lua tick far longer than its
    wall-clock budget,
  - the cycle log reads whole to its last frame (`trot log show` finds no bad stretch),
  - the attacks were seen: reload failures, tick errors and budget aborts counted, datagrams
    counted in the inbox.

One JSON line of figures at the end. Usage:
  tests/soak/soak.py --bin build/host/bin --seconds 600 [--flood-rate 50000]
"""
import argparse
import json
import os
import random
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
GOOD = "good.lua"


def rss_kib(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


def free_port_pair():
    """A GameController port and a team port base (team 1 listens on base + 1) nobody holds."""
    for _ in range(100):
        gc = random.randint(20000, 40000)
        base = random.randint(40000, 60000)
        ok = True
        for port in (gc, base + 1):
            s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                ok = False
            finally:
                s.close()
        if ok:
            return gc, base
    raise RuntimeError("no free UDP ports")


class Flood(threading.Thread):
    """Datagrams at about `rate` a second to the firmware's ports: random bytes, and copies of a
    real GameController packet naming our team with stale packet numbers, from 127.0.0.2 (another
    local address: a spoofer)."""

    def __init__(self, ports, rate, packet):
        super().__init__(daemon=True)
        self.ports = ports
        self.rate = rate
        self.packet = bytearray(packet)
        self.sent = 0
        self.stop = threading.Event()

    def run(self):
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            sock.bind(("127.0.0.2", 0))
        except OSError:
            sock.bind(("127.0.0.1", 0))
        rng = random.Random(7)
        junk = [bytes(rng.getrandbits(8) for _ in range(rng.randint(1, 1400))) for _ in range(64)]
        burst = 200
        start = time.monotonic()
        while not self.stop.is_set():
            for i in range(burst):
                port = self.ports[i % len(self.ports)]
                if i % 4 == 0 and len(self.packet) > 5:
                    self.packet[5] = rng.randint(0, 255)
                    data = bytes(self.packet)
                else:
                    data = junk[i % len(junk)]
                try:
                    sock.sendto(data, ("127.0.0.1", port))
                    self.sent += 1
                except OSError:
                    pass
            ahead = self.sent / self.rate - (time.monotonic() - start)
            if ahead > 0:
                time.sleep(ahead)
        sock.close()


# The attacks that reach the heap caps come first, so that the warm-up has met the largest heaps.
HEAVY = ["memory_hog.lua", "concat_hog.lua", "memory_shared.lua", "sort.lua"]


def scripts():
    folder = os.path.join(HERE, "hostile")
    names = sorted(n for n in os.listdir(folder) if n.endswith(".lua") and n != GOOD and n not in HEAVY)
    return folder, HEAVY + names


def swap(target, source):
    # Written beside and renamed: the watcher sees one MOVED_TO, never a half-written file.
    tmp = os.path.join(os.path.dirname(target), ".main.lua.tmp")
    shutil.copyfile(source, tmp)
    os.replace(tmp, target)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build/host/bin"), help="folder of trot-firmware and trot")
    ap.add_argument("--seconds", type=float, default=600.0)
    ap.add_argument("--swap-s", type=float, default=3.0, help="seconds between two script swaps")
    ap.add_argument("--flood-rate", type=float, default=50000.0, help="datagrams per second")
    ap.add_argument("--warmup-s", type=float, default=None,
                    help="default: one round of every attack, at most half the run")
    ap.add_argument("--max-growth-kib", type=int, default=1024)
    ap.add_argument("--keep", action="store_true", help="keep the work folder (log, human log)")
    ap.add_argument("--only", default="", help="comma list of attacks (file names without .lua) to run, in order")
    args = ap.parse_args()
    folder, hostile = scripts()
    if args.only:
        hostile = [name + ".lua" for name in args.only.split(",")]
    warmup = args.warmup_s if args.warmup_s is not None else min(args.seconds / 2, 2 * len(hostile) * args.swap_s)

    work = tempfile.mkdtemp(prefix="trot_soak_")
    behaviors = os.path.join(work, "behaviors")
    shutil.copytree(os.path.join(ROOT, "behaviors/lua/core"), os.path.join(behaviors, "core"))
    shutil.copyfile(os.path.join(HERE, "soak_attack.lua"), os.path.join(behaviors, "soak_attack.lua"))
    swap(os.path.join(behaviors, "main.lua"), os.path.join(folder, GOOD))
    log = os.path.join(work, "soak.log")
    human = os.path.join(work, "human.log")
    gc_port, team_base = free_port_pair()
    with open(os.path.join(ROOT, "tests/data/gamecontroller/v15_playing.bin"), "rb") as f:
        packet = f.read()
    liveness_ms = 2000
    tick_wall_us = 20000
    cmd = [os.path.join(args.bin, "trot-firmware"), "--backend", "sim", "--seed", "5", "--team", "5",
           "--player", "1", "--behaviors", behaviors, "--log", log, "--human-log", human, "--stats",
           "--set", "log.level=warn", "--set", "log.image_every=0", "--set", "behavior.lua.root=soak",
           "--set", f"network.gamecontroller_port={gc_port}", "--set", f"network.team_port_base={team_base}",
           "--set", f"cognition.liveness_ms={liveness_ms}", "--set", f"behavior.lua.tick_wall_us={tick_wall_us}"]
    # stderr to a file: a pipe nobody reads fills at 64 KiB and then blocks the firmware's logging
    # (and with it the cognition cycle).
    err_file = open(os.path.join(work, "stderr.txt"), "w+")
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=err_file, text=True)
    flood = Flood([gc_port, team_base + 5], args.flood_rate, packet)
    flood.start()
    start = time.monotonic()
    samples = []  # (time, RSS) every half second
    good_samples = []  # (time, RSS) at the end of each stretch of good code: comparable states
    swaps = 0
    next_swap = start + args.swap_s
    order = hostile[:]
    while time.monotonic() - start < args.seconds and proc.poll() is None:
        time.sleep(0.5)
        now = time.monotonic()
        samples.append((now - start, rss_kib(proc.pid)))
        if now >= next_swap:
            # Hostile and good code alternate, so that every attack meets a running behaviour.
            if swaps % 2 == 0:
                good_samples.append(samples[-1])
            name = GOOD if swaps % 2 else order[(swaps // 2) % len(order)]
            swap(os.path.join(behaviors, "main.lua"), os.path.join(folder, name))
            swaps += 1
            next_swap = now + args.swap_s
    alive = proc.poll() is None
    flood.stop.set()
    flood.join()
    if alive:
        proc.send_signal(signal.SIGINT)
    try:
        out, _ = proc.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, _ = proc.communicate()
    err_file.seek(0)
    err = err_file.read()
    err_file.close()
    problems = []
    if not alive:
        problems.append(f"trot-firmware ended early with status {proc.returncode}: {err[-2000:]}")
    elif proc.returncode != 0:
        problems.append(f"trot-firmware exited with status {proc.returncode}: {err[-2000:]}")
    try:
        stats = json.loads(out[out.index("{"):])
    except (ValueError, json.JSONDecodeError):
        stats = {}
        problems.append("no --stats JSON on stdout")
    after = [kib for t, kib in samples if t >= warmup]
    good_after = [kib for t, kib in good_samples if t >= warmup]
    if len(good_after) < 2:
        problems.append("too short a run to compare resident memory after the warm-up")
    growth = (good_after[-1] - good_after[0]) if len(good_after) >= 2 else 0
    peak_growth = (max(after) - after[0]) if len(after) >= 2 else 0
    if growth >= args.max_growth_kib:
        problems.append(f"resident memory grew {growth} KiB after the warm-up (limit {args.max_growth_kib})")
    cognition = stats.get("loops", {}).get("cognition", {})
    lua = stats.get("lua", {})
    inbox = stats.get("inbox", {})
    cycle_max_ms = cognition.get("cycle_us_max", 0) / 1000.0
    if cycle_max_ms >= liveness_ms:
        problems.append(f"a cognition cycle took {cycle_max_ms:.1f} ms, past the liveness bound of {liveness_ms} ms")
    tick_max_ms = lua.get("tick_us_max", 0) / 1000.0
    if stats and tick_max_ms > 10 * tick_wall_us / 1000.0:
        problems.append(f"a Lua tick took {tick_max_ms:.1f} ms, far past its budget of {tick_wall_us / 1000} ms")
    if stats and (lua.get("reload_failures", 0) == 0 or lua.get("budget_aborts", 0) == 0 or lua.get("errors", 0) == 0):
        problems.append(f"the attacks left no trace in the stats: {json.dumps(lua)[:600]}")
    if stats and inbox.get("received", 0) == 0:
        problems.append("the flood never reached the inbox")
    shown = subprocess.run([os.path.join(args.bin, "trot"), "log", "show", log, "--only", "FrameInfo"],
                           capture_output=True, text=True)
    frames = sum(1 for line in shown.stdout.splitlines() if '"cycle"' in line)
    if shown.returncode != 0 or shown.stderr.strip():
        problems.append(f"the cycle log does not read whole: status {shown.returncode}, {shown.stderr.strip()[:400]}")
    figures = {
        "seconds": round(time.monotonic() - start, 1), "swaps": swaps, "datagrams_sent": flood.sent,
        "warmup_s": warmup, "rss_kib_after_warmup": good_after[0] if good_after else None,
        "rss_kib_end": good_after[-1] if good_after else None, "rss_growth_kib": growth,
        "rss_kib_min": min(after) if after else None, "rss_kib_max": max(after) if after else None,
        "rss_peak_growth_kib": peak_growth,
        "cognition_cycles": cognition.get("cycles"), "cognition_cycle_ms_max": round(cycle_max_ms, 2),
        "cognition_cycle_us_p99": cognition.get("cycle_us_p99"), "overruns": cognition.get("overruns"),
        "slips": cognition.get("slips"), "lua_tick_ms_max": round(tick_max_ms, 2),
        "lua_reloads": lua.get("reloads"), "lua_reload_failures": lua.get("reload_failures"),
        "lua_errors": lua.get("errors"), "lua_budget_aborts": lua.get("budget_aborts"),
        "lua_heap_kib_peak": lua.get("heap_kib_peak"), "inbox": inbox, "log_frames": frames,
        "gamecontroller": stats.get("gamecontroller"), "problems": problems,
    }
    print(json.dumps(figures))
    if args.keep:
        print(f"soak: work folder {work}", file=sys.stderr)
    else:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
