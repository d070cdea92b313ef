#!/usr/bin/env python3
"""End to end: a `trot match --realtime --view` with the red team's behaviours in a copy; a good
edit of a Lua file must show as a reload in the view within 1 s and in the match's log; a broken
edit as a rejected reload with its file:line; pause, step and speed hold the match; the robots
keep playing and the match ends normally.
With --reloads N it also prints the figure: the median time from saving the file to the view
reporting the reload, over N edits (the page polls /api/state at most every 50 ms on top of it).

Usage: view_live.py TROT SOURCE_DIR [--reloads N] [--minutes M]
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request

POLL_S = 0.005


def get(url, path):
    with urllib.request.urlopen(url + path, timeout=5) as r:
        return r.read()


def state(url):
    return json.loads(get(url, "api/state"))


def red_live(s):
    return [r for r in s["robots"] if r["team"] == "red" and r.get("live")]


def wait_for(url, what, deadline_s, predicate):
    end = time.monotonic() + deadline_s
    while time.monotonic() < end:
        s = state(url)
        if predicate(s):
            return s, time.monotonic()
        time.sleep(POLL_S)
    sys.exit(f"view_live: {what} not seen within {deadline_s} s")


def start_match(trot, behaviors, out, minutes):
    log = open(os.path.join(out, "stderr.txt"), "w+")
    proc = subprocess.Popen([trot, "match", "--realtime", "--minutes", str(minutes), "--players", "2",
                             "--seed", "5", "--view", "127.0.0.1:0", "--red-behaviors", behaviors, "--out", out],
                            stdout=subprocess.PIPE, stderr=log, text=True)
    end = time.monotonic() + 60
    while time.monotonic() < end:
        log.seek(0)
        m = re.search(r"view on (http://127\.0\.0\.1:\d+/)", log.read())
        if m:
            return proc, log, m.group(1)
        if proc.poll() is not None:
            log.seek(0)
            sys.exit("view_live: the match ended before serving the view:\n" + log.read())
        time.sleep(0.05)
    proc.kill()
    sys.exit("view_live: no view address on stderr")


def control(url, cmd, value=None):
    query = f"api/control?cmd={cmd}" + (f"&value={value}" if value is not None else "")
    req = urllib.request.Request(url + query, method="POST")
    with urllib.request.urlopen(req, timeout=5) as r:
        return json.loads(r.read())


# The page's controls hold the match: paused it stands, a step is one cognition frame (40 ms of
# simulated time), at 4x it runs four times the wall clock, then back to 1x.
def check_controls(url):
    control(url, "pause")
    time.sleep(0.2)
    held = state(url)["time_s"]
    time.sleep(0.5)
    assert state(url)["time_s"] == held, "a paused match went on"
    control(url, "step", 1)
    s, _ = wait_for(url, "one step", 5, lambda s: s["time_s"] > held)
    time.sleep(0.3)
    stepped = state(url)["time_s"]
    assert abs(stepped - held - 0.04) < 1e-6, f"a step ran {stepped - held:.3f} s"
    control(url, "speed", 4)
    control(url, "resume")
    t0, w0 = state(url)["time_s"], time.monotonic()
    time.sleep(1.0)
    t1, w1 = state(url)["time_s"], time.monotonic()
    control(url, "speed", 1)
    factor = (t1 - t0) / (w1 - w0)
    assert 2.5 < factor < 4.5, f"at 4x the match ran {factor:.2f}x real time"
    return factor


def reloads(s):
    return min(r["behavior"]["reloads"] for r in red_live(s))


def edit_and_time(url, main_lua, original, k):
    before = reloads(state(url))
    with open(main_lua, "w") as f:
        f.write(original + f"\n-- edit {k}\n")
    saved = time.monotonic()
    _, seen = wait_for(url, f"reload {k}", 5, lambda s: reloads(s) > before)
    return seen - saved


def main():
    p = argparse.ArgumentParser()
    p.add_argument("trot")
    p.add_argument("source")
    p.add_argument("--reloads", type=int, default=3)
    p.add_argument("--minutes", type=float, default=0.25)
    a = p.parse_args()
    work = tempfile.mkdtemp(prefix="trot_view_live_")
    try:
        behaviors = os.path.join(work, "lua")
        shutil.copytree(os.path.join(a.source, "behaviors", "lua"), behaviors)
        main_lua = os.path.join(behaviors, "main.lua")
        original = open(main_lua).read()
        proc, log, url = start_match(a.trot, behaviors, work, a.minutes)
        page = get(url, "").decode()
        assert '<canvas id="field"' in page, "the page is not served"
        s, _ = wait_for(url, "two live red robots", 30, lambda s: len(red_live(s)) == 2 and s["truth"])
        assert len(s["robots"]) == 4, s["robots"]

        times = [edit_and_time(url, main_lua, original, k) for k in range(a.reloads)]
        assert max(times) < 1.0, f"a reload took {max(times):.3f} s to show"

        factor = check_controls(url)

        # A broken edit: the old code keeps running, the view names the file and line.
        broken_line = original.count("\n") + 2
        failures = min(r["behavior"]["reload_failures"] for r in red_live(state(url)))
        with open(main_lua, "w") as f:
            f.write(original + "\nlocal broken = = 1\n")
        s, _ = wait_for(url, "the rejected reload", 5,
                        lambda s: min(r["behavior"]["reload_failures"] for r in red_live(s)) > failures)
        for r in red_live(s):
            e = r["behavior"]["last_error"]
            assert e["file"].endswith("main.lua") and e["line"] == broken_line, e
        cycle = red_live(s)[0]["cycle"]
        with open(main_lua, "w") as f:
            f.write(original)
        s, _ = wait_for(url, "the robots playing on", 5, lambda s: red_live(s)[0]["cycle"] > cycle + 10)

        code = proc.wait(timeout=600)
        out = proc.stdout.read()
        log.seek(0)
        err = log.read()
        assert code == 0, f"match exit status {code}:\n{err}"
        assert "final score" in out, out
        for robot in ("red1", "red2"):
            assert f"lua {robot}: reloaded" in err, err
            assert re.search(rf"lua {robot}: reload rejected.*main\.lua:{broken_line}", err), err
        assert "lua blue1" not in err, "the blue team's files were not edited"
        print(f"view_live: {len(times)} reloads shown after {statistics.median(times) * 1000:.0f} ms median "
              f"(min {min(times) * 1000:.0f}, max {max(times) * 1000:.0f}); pause held, a step ran 40 ms, 4x ran {factor:.2f}x; "
              f"the rejected edit named main.lua:{broken_line}")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
