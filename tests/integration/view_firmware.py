#!/usr/bin/env python3
"""`trot-firmware --backend sim --view`: one robot's view, its snapshot advancing, the camera,
and a port in use refused with status 2.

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


def main():
    firmware = sys.argv[1]
    proc = subprocess.Popen([firmware, "--backend", "sim", "--view", "127.0.0.1:0", "--team", "3", "--player", "2"],
                            stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True)
    try:
        url = None
        for _ in range(50):
            m = re.search(r"view on (http://127\.0\.0\.1:(\d+)/)", proc.stderr.readline())
            if m:
                url, port = m.group(1), m.group(2)
                break
        assert url, "no view address on stderr"
        info = json.loads(get(url, "api/info"))
        assert info["title"] == "trot-firmware team 3 player 2" and info["controls"] is False, info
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
        print(f"view_firmware: cycles {cycles[0]} -> {cycles[-1]} on the page, camera {w}x{h}; a port in use refused")
    finally:
        proc.terminate()
        proc.wait(timeout=10)


if __name__ == "__main__":
    main()
