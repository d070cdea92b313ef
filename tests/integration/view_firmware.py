#!/usr/bin/env python3
"""`trot-firmware --backend sim --view`: one robot's view, its snapshot advancing, the camera,
and a port in use refused with status 2; in lockstep the simulator's truth on the page and the
page's controls (pause holds the firmware, a step runs one cognition cycle, resume), and a
paused firmware still ends on SIGTERM.

Usage: view_firmware.py TROT_FIRMWARE
"""
import json
import re
import subprocess
import sys
import time
import urllib.error
import urllib.request


def get(url, path):
    with urllib.request.urlopen(url + path, timeout=5) as r:
        return r.read()


def post(url, path):
    req = urllib.request.Request(url + path, method="POST")
    with urllib.request.urlopen(req, timeout=5) as r:
        return json.loads(r.read())


def start(firmware, *extra):
    proc = subprocess.Popen([firmware, "--backend", "sim", "--view", "127.0.0.1:0", "--team", "3", "--player", "2",
                             *extra], stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True)
    for _ in range(50):
        m = re.search(r"view on (http://127\.0\.0\.1:(\d+)/)", proc.stderr.readline())
        if m:
            return proc, m.group(1), m.group(2)
    proc.kill()
    sys.exit("view_firmware: no view address on stderr")


def live_cycle(url):
    for _ in range(100):
        state = json.loads(get(url, "api/state"))
        if state["robots"][0].get("live"):
            return state, state["robots"][0]["cycle"]
        time.sleep(0.05)
    sys.exit("view_firmware: the robot never showed a snapshot")


def lockstep(firmware):
    """Truth and controls when the firmware owns its simulator's time."""
    proc, url, _ = start(firmware, "--lockstep")
    try:
        info = json.loads(get(url, "api/info"))
        assert info["controls"] is True and info["title"].endswith("(simulator)"), info
        post(url, "api/control?cmd=pause")
        state, paused_at = live_cycle(url)
        time.sleep(0.3)
        state = json.loads(get(url, "api/state"))
        assert state["robots"][0]["cycle"] == paused_at, "a paused firmware ran on"
        assert state["truth"] is True and "x" in state["ball"], state
        # No referee in a single firmware's world: no score or clock, the state the robot obeys.
        assert "score" not in state and state["state"] == state["robots"][0]["game"]["state"], state
        truth = state["robots"][0]["truth"]
        believed = state["robots"][0]["believed"]["pose"]
        assert abs(truth["x"]) <= 3000 and abs(truth["y"]) <= 2000 and "x" in believed, state["robots"][0]
        post(url, "api/control?cmd=step&value=1")
        for _ in range(50):
            stepped = json.loads(get(url, "api/state"))["robots"][0]["cycle"]
            if stepped != paused_at:
                break
            time.sleep(0.02)
        time.sleep(0.2)
        stepped = json.loads(get(url, "api/state"))["robots"][0]["cycle"]
        assert stepped == paused_at + 1, (paused_at, stepped)
        proc.terminate()
        assert proc.wait(timeout=10) == 0, "a paused firmware did not end on SIGTERM"
        return paused_at, stepped
    finally:
        if proc.poll() is None:
            proc.kill()


def main():
    firmware = sys.argv[1]
    paused_at, stepped = lockstep(firmware)
    proc, url, port = start(firmware)
    try:
        info = json.loads(get(url, "api/info"))
        assert info["title"].startswith("trot-firmware team 3 player 2") and info["controls"] is False, info
        cycles = []
        for _ in range(100):
            robot = json.loads(get(url, "api/state"))["robots"][0]
            if robot.get("live"):
                cycles.append(robot["cycle"])
                if len(cycles) > 1 and cycles[-1] > cycles[0]:
                    break
            time.sleep(0.05)
        assert len(cycles) > 1 and cycles[-1] > cycles[0], f"the snapshot did not advance: {cycles}"
        assert robot["name"] == "red2" and "behavior" in robot and "believed" in robot, robot
        for _ in range(50):
            try:
                frame = get(url, "api/camera?robot=0")
                break
            except urllib.error.HTTPError:
                time.sleep(0.05)
        n = int.from_bytes(frame[0:4], "little")
        w = int.from_bytes(frame[4 + n:6 + n], "little")
        h = int.from_bytes(frame[6 + n:8 + n], "little")
        assert w > 0 and h > 0 and len(frame) == 8 + n + 5 * w * h, (w, h, len(frame))
        busy = subprocess.run([firmware, "--backend", "sim", "--view", f"127.0.0.1:{port}", "--cycles", "5"],
                              capture_output=True, text=True, timeout=60)
        assert busy.returncode == 2 and "cannot listen" in busy.stderr, busy
        print(f"view_firmware: cycles {cycles[0]} -> {cycles[-1]} on the page, camera {w}x{h}; a port in use refused; "
              f"lockstep: truth shown, paused at cycle {paused_at}, one step to {stepped}, SIGTERM while paused")
    finally:
        proc.terminate()
        proc.wait(timeout=10)


if __name__ == "__main__":
    main()
