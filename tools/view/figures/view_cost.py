#!/usr/bin/env python3
"""The view's cost on a match: the same seeded match without and with --view, the latter with a
client that polls /api/state as the page does (again as soon as an answer came, at most every
50 ms) and asks for a camera frame every 200 ms. Prints both realtime factors (summary.json) and
the states per second the client got.

Usage: view_cost.py TROT [--minutes M] [--seed S]
"""
import argparse
import json
import os
import re
import subprocess
import tempfile
import threading
import time
import urllib.error
import urllib.request


def run(trot, args, out, poll):
    os.makedirs(out, exist_ok=True)
    log = open(os.path.join(out, "stderr.txt"), "w+")
    proc = subprocess.Popen([trot, "match", "--out", out] + args, stdout=subprocess.DEVNULL, stderr=log)
    states = 0
    started = None
    if poll:
        url = None
        while url is None and proc.poll() is None:
            log.seek(0)
            m = re.search(r"view on (http://127\.0\.0\.1:\d+/)", log.read())
            url = m.group(1) if m else None
            time.sleep(0.01)
        started = time.monotonic()
        last_camera = 0.0
        while proc.poll() is None:
            t0 = time.monotonic()
            try:
                urllib.request.urlopen(url + "api/state", timeout=5).read()
                states += 1
                if t0 - last_camera > 0.2:
                    last_camera = t0
                    try:
                        urllib.request.urlopen(url + "api/camera?robot=0", timeout=5).read()
                    except urllib.error.HTTPError:
                        pass
            except OSError:
                break
            time.sleep(max(0.0, 0.05 - (time.monotonic() - t0)))
    proc.wait()
    rate = states / (time.monotonic() - started) if started else 0.0
    return json.load(open(os.path.join(out, "summary.json")))["realtime_factor"], rate


def main():
    p = argparse.ArgumentParser()
    p.add_argument("trot")
    p.add_argument("--minutes", type=float, default=1.0)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    args = ["--minutes", str(a.minutes), "--seed", str(a.seed)]
    with tempfile.TemporaryDirectory() as work:
        plain, _ = run(a.trot, args, os.path.join(work, "plain"), False)
        viewed, rate = run(a.trot, args + ["--view", "127.0.0.1:0"], os.path.join(work, "viewed"), True)
    print(f"view_cost: realtime factor {plain:.2f}x without --view, {viewed:.2f}x with --view and a page-like client "
          f"({rate:.1f} states/s); cost {100.0 * (1.0 - viewed / plain):.1f} %")


if __name__ == "__main__":
    main()
