#!/usr/bin/env python3
"""`trot view DIR` replays a finished match: a short match is played with every robot's cycle log,
then its folder is served; the page, the info (replay, its length, the logs), the state at a
sought time (the true poses of track.csv, the beliefs of localization.csv, and from each robot's
log its believed ball, behaviour, role and team messages, as the log says them), the camera of a
robot from its log, pause and step. A folder with a malformed track.csv is refused with the file
and line, one with a corrupt log with the log's name.

Usage: view_replay.py TROT
"""
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import urllib.request


def call(url, path, method="GET"):
    req = urllib.request.Request(url + path, method=method)
    with urllib.request.urlopen(req, timeout=5) as r:
        return r.read()


def serve(trot, folder):
    proc = subprocess.Popen([trot, "view", folder, "--view", "127.0.0.1:0", "--for", "60"],
                            stderr=subprocess.PIPE, text=True)
    line = proc.stderr.readline()
    m = re.search(r"on (http://127\.0\.0\.1:\d+/)", line)
    if not m:
        proc.kill()
        sys.exit("view_replay: no address: " + line + proc.stderr.read())
    return proc, m.group(1)


def logged_cycle(trot, log, t):
    """The `trot log show` line of the last cycle at or before t (s)."""
    shown = subprocess.run([trot, "log", "show", log], check=True, capture_output=True, text=True).stdout
    best = None
    for line in shown.splitlines()[1:]:
        cycle = json.loads(line)
        if cycle["FrameInfo"]["time"] * 1e-9 <= t + 1e-9:
            best = cycle
    return best


def check_logged_robot(trot, out, s, t):
    """Each robot's replayed beliefs and behaviour are what its log holds for that time."""
    for robot in s["robots"]:
        cycle = logged_cycle(trot, os.path.join(out, robot["name"] + ".log"), t)
        assert robot.get("live") and robot["cycle"] == cycle["cycle"], (robot.get("cycle"), cycle["cycle"])
        ball = robot["believed"]["ball"]
        assert abs(ball["x"] - cycle["BallModel"]["fieldPosition"]["x"]) < 1e-3, (ball, cycle["BallModel"])
        assert abs(robot["believed"]["pose"]["x"] - cycle["RobotPose"]["pose"]["x"]) < 1e-3
        status = cycle["BehaviorStatus"]
        assert robot["behavior"]["running"] == status["behavior"] and status["behavior"], (robot["behavior"], status)
        assert robot["behavior"]["state"] == status["state"], (robot["behavior"], status)
        assert robot["messages"]["sent"] >= 1 and robot["messages"]["heard"] >= 1, robot["messages"]


def check_camera(url):
    """The camera frame of robot 0 from its log: the layout camera_frame.hpp gives."""
    frame = call(url, "api/camera?robot=0")
    n = struct.unpack_from("<I", frame, 0)[0]
    json.loads(frame[4:4 + n])
    width, height = struct.unpack_from("<HH", frame, 4 + n)
    assert (width, height) == (208, 160), (width, height)
    assert len(frame) == 4 + n + 4 + width * height * 5, len(frame)


def main():
    trot = sys.argv[1]
    work = tempfile.mkdtemp(prefix="trot_view_replay_")
    try:
        out = os.path.join(work, "match")
        subprocess.run([trot, "match", "--minutes", "0.1", "--players", "2", "--seed", "3", "--out", out,
                        "--robot-logs", "all"], check=True, stdout=subprocess.DEVNULL)
        logs = sorted(f for f in os.listdir(out) if f.endswith(".log"))
        assert logs == ["blue1.log", "blue2.log", "red1.log", "red2.log"], logs
        summary = json.load(open(os.path.join(out, "summary.json")))
        track = open(os.path.join(out, "track.csv")).read().splitlines()
        proc, url = serve(trot, out)
        try:
            assert b'<canvas id="field"' in call(url, "")
            info = json.loads(call(url, "api/info"))
            assert info["mode"] == "replay", info
            last = float(track[-1].split(",")[0])
            assert abs(info["duration_s"] - last) < 1e-6, (info["duration_s"], last)
            assert "seed 3" in info["title"], info["title"]
            call(url, "api/control?cmd=pause", "POST")
            row = track[len(track) // 2].split(",")
            t = float(row[0])
            call(url, f"api/seek?t={t}", "POST")
            s = json.loads(call(url, "api/state"))
            assert abs(s["time_s"] - t) < 1e-6, (s["time_s"], t)
            assert len(s["robots"]) == 4
            assert abs(s["ball"]["x"] - float(row[1])) < 1e-6 and abs(s["robots"][0]["truth"]["x"] - float(row[3])) < 1e-6
            assert "believed" in s["robots"][0], s["robots"][0]
            check_logged_robot(trot, out, s, t)
            check_camera(url)
            time.sleep(0.3)
            assert json.loads(call(url, "api/state"))["time_s"] == s["time_s"], "a paused replay moved"
            call(url, "api/control?cmd=step&value=1", "POST")
            after = json.loads(call(url, "api/state"))["time_s"]
            assert abs(after - float(track[len(track) // 2 + 1].split(",")[0])) < 1e-6, after
            call(url, f"api/seek?t={last + 100}", "POST")
            s = json.loads(call(url, "api/state"))
            assert s["score"] == summary["score"], (s["score"], summary["score"])
            call(url, "api/control?cmd=resume", "POST")
            call(url, "api/seek?t=0", "POST")
            time.sleep(0.5)
            assert json.loads(call(url, "api/state"))["time_s"] > 0.2, "a playing replay stood still"
        finally:
            proc.terminate()
            proc.wait(timeout=10)

        track_text = open(os.path.join(out, "track.csv")).read()
        with open(os.path.join(out, "track.csv"), "a") as f:
            f.write("1e9,oops,0\n")
        bad = subprocess.run([trot, "view", out, "--view", "127.0.0.1:0", "--for", "1"], capture_output=True, text=True)
        assert bad.returncode == 2, bad
        assert re.search(rf"track\.csv:{len(track) + 1}: ", bad.stderr), bad.stderr
        with open(os.path.join(out, "track.csv"), "w") as f:
            f.write(track_text)
        with open(os.path.join(out, "blue2.log"), "r+b") as f:
            f.seek(0)
            f.write(b"XXXX")
        bad = subprocess.run([trot, "view", out, "--view", "127.0.0.1:0", "--for", "1"], capture_output=True, text=True)
        assert bad.returncode == 2 and "blue2.log" in bad.stderr, bad
        print("view_replay: replay served with the robots' logs (beliefs, behaviour, messages, camera), sought, "
              "paused, stepped; a malformed track refused with file:line, a corrupt log by name")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
