#!/usr/bin/env python3
"""The live view in headless Chromium (Debian's chromium and chromium-driver, driven over the
WebDriver protocol with the standard library): a running `trot match --realtime --view` with
the red team's behaviours in a copy. The page must show the score, eight robots on the canvas
(counted by the page and seen as team-coloured pixels) and a robot's panel; a screenshot is kept.
An edit of a Lua file must show on the page as a reload within 1 s, a broken edit as an error
with file:line; the robots keep playing; the server outlives the closed browser.
Prints the figures: the median time from saving the file to the page showing the reload, and the
page's update rate.

Usage: view_browser.py TROT SOURCE_DIR SCREENSHOT.png [--reloads N]
Exit status 77 (skipped) when chromium or chromedriver is not installed.
"""
import argparse
import base64
import json
import os
import re
import shutil
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request

CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"
# Without the background-networking flags Chromium keeps dialling out on a closed network.
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--window-size=1400,900"]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class WebDriver:
    def __init__(self, port, profile):
        self.base = f"http://127.0.0.1:{port}"
        caps = {"capabilities": {"alwaysMatch": {"browserName": "chrome", "goog:chromeOptions": {
            "binary": CHROMIUM, "args": CHROMIUM_ARGS + [f"--user-data-dir={profile}"]}}}}
        self.session = self.call("POST", "/session", caps)["sessionId"]

    def call(self, method, path, body=None):
        data = json.dumps(body).encode() if body is not None else None
        req = urllib.request.Request(self.base + path, data=data, method=method,
                                     headers={"Content-Type": "application/json"})
        with urllib.request.urlopen(req, timeout=60) as r:
            answer = json.loads(r.read())
        value = answer.get("value", answer)
        if isinstance(value, dict) and "error" in value:
            raise RuntimeError(f"webdriver {path}: {value['error']}: {value.get('message')}")
        return value

    def go(self, url):
        self.call("POST", f"/session/{self.session}/url", {"url": url})

    def js(self, script, *args):
        return self.call("POST", f"/session/{self.session}/execute/sync", {"script": script, "args": list(args)})

    def screenshot(self, path):
        png = base64.b64decode(self.call("GET", f"/session/{self.session}/screenshot"))
        with open(path, "wb") as f:
            f.write(png)

    def close(self):
        self.call("DELETE", f"/session/{self.session}")


def wait_js(driver, what, deadline_s, script, *args):
    end = time.monotonic() + deadline_s
    while time.monotonic() < end:
        value = driver.js(script, *args)
        if value:
            return value
        time.sleep(0.01)
    sys.exit(f"view_browser: {what} not seen within {deadline_s} s")


def start_match(trot, behaviors, out):
    log = open(os.path.join(out, "stderr.txt"), "w+")
    proc = subprocess.Popen([trot, "match", "--realtime", "--minutes", "1", "--players", "4", "--seed", "2",
                             "--view", "127.0.0.1:0", "--red-behaviors", behaviors, "--out", out],
                            stdout=subprocess.DEVNULL, stderr=log)
    end = time.monotonic() + 60
    while time.monotonic() < end:
        log.seek(0)
        m = re.search(r"view on (http://127\.0\.0\.1:\d+/)", log.read())
        if m:
            return proc, m.group(1)
        if proc.poll() is not None:
            sys.exit("view_browser: the match ended before serving the view")
        time.sleep(0.05)
    proc.kill()
    sys.exit("view_browser: no view address on stderr")


# Pixels of the canvas within a few levels of the red team's colour (#ff5050).
COUNT_RED = """
const c = document.getElementById('field'), d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
let n = 0;
for (let i = 0; i < d.length; i += 4) if (d[i] > 240 && Math.abs(d[i + 1] - 80) < 12 && Math.abs(d[i + 2] - 80) < 12) n++;
return n;"""


def main():
    p = argparse.ArgumentParser()
    p.add_argument("trot")
    p.add_argument("source")
    p.add_argument("screenshot")
    p.add_argument("--reloads", type=int, default=3)
    a = p.parse_args()
    if not (os.access(CHROMIUM, os.X_OK) and os.access(CHROMEDRIVER, os.X_OK)):
        print("view_browser: chromium or chromedriver not installed (toolchain/install-deps.sh)")
        sys.exit(77)
    work = tempfile.mkdtemp(prefix="trot_view_browser_")
    procs = []
    try:
        behaviors = os.path.join(work, "lua")
        shutil.copytree(os.path.join(a.source, "behaviors", "lua"), behaviors)
        main_lua = os.path.join(behaviors, "main.lua")
        original = open(main_lua).read()
        match, url = start_match(a.trot, behaviors, work)
        procs.append(match)
        port = free_port()
        procs.append(subprocess.Popen([CHROMEDRIVER, f"--port={port}"], stdout=subprocess.DEVNULL,
                                      stderr=subprocess.DEVNULL))
        for _ in range(100):
            try:
                urllib.request.urlopen(f"http://127.0.0.1:{port}/status", timeout=1)
                break
            except OSError:
                time.sleep(0.1)
        driver = WebDriver(port, os.path.join(work, "profile"))
        driver.go(url)
        wait_js(driver, "eight robots drawn", 60,
                "return window.trotView && document.getElementById('field').dataset.robotsDrawn === '8'"
                " && window.trotView.state.robots.filter(r => r.live).length === 8")
        score = driver.js("return document.getElementById('score').textContent")
        assert re.fullmatch(r"red \d+ : \d+ blue", " ".join(score.split())), score
        clock = driver.js("return document.getElementById('clock').textContent")
        assert re.match(r"half [12]\s+\d+:\d\d", clock), clock
        assert driver.js(COUNT_RED) > 200, "no red robots on the canvas"
        driver.js("document.querySelector('#robot-list button').click()")
        panel = wait_js(driver, "the robot panel", 5,
                        "const p = document.getElementById('panel-robot'); return p && document.getElementById('panel-path') &&"
                        " [p.textContent, document.getElementById('panel-path').textContent,"
                        " document.getElementById('panel-reloads').textContent]")
        assert panel[0] == "red1" and panel[1] and panel[2].isdigit(), panel
        time.sleep(2)
        rate_plain = driver.js("return window.trotView.rate")
        costs = [driver.js("return [window.trotView.fetchMs, window.trotView.drawMs]") for _ in range(10)]
        fetch_ms = sorted(c[0] for c in costs)[5]
        draw_ms = sorted(c[1] for c in costs)[5]
        driver.js("document.getElementById('show-camera').click()")
        wait_js(driver, "the camera image", 10,
                "const c = document.getElementById('camera'); const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;"
                " for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] > 30) return true; return false;")
        time.sleep(2)
        rate = driver.js("return window.trotView.rate")
        driver.screenshot(a.screenshot)

        times = []
        for k in range(a.reloads):
            before = driver.js("return window.trotView.panel.lastReloadSeenMs")
            with open(main_lua, "w") as f:
                f.write(original + f"\n-- edit {k}\n")
            saved_ms = time.time() * 1000.0
            seen_ms = wait_js(driver, f"reload {k} on the page", 5,
                              "const t = window.trotView.panel.lastReloadSeenMs; return t > arguments[0] ? t : 0", before)
            times.append((seen_ms - saved_ms) / 1000.0)
            time.sleep(0.3)
        assert max(times) < 1.0, f"a reload took {max(times):.3f} s to show: {times}"
        assert "reloaded" in driver.js("return document.getElementById('events').textContent")

        broken_line = original.count("\n") + 2
        with open(main_lua, "w") as f:
            f.write(original + "\nlocal broken = = 1\n")
        wait_js(driver, "the error with file:line", 5,
                "return document.getElementById('events').textContent.includes('main.lua:' + arguments[0])", broken_line)
        with open(main_lua, "w") as f:
            f.write(original)
        cycle = driver.js("return window.trotView.state.robots[0].cycle")
        wait_js(driver, "the robots playing on", 5, "return window.trotView.state.robots[0].cycle > arguments[0] + 10", cycle)
        driver.close()
        time.sleep(0.5)
        with urllib.request.urlopen(url + "api/state", timeout=5) as r:
            assert json.loads(r.read())["robots"], "the server did not outlive the browser"
        print(f"view_browser: page shows score '{' '.join(score.split())}', 8 robots, the panel of red1, the camera; "
              f"{rate_plain} updates/s ({rate} with the camera shown; request {fetch_ms:.0f} ms, drawing {draw_ms:.0f} ms); {len(times)} reloads shown after {statistics.median(times) * 1000:.0f} ms median "
              f"(min {min(times) * 1000:.0f}, max {max(times) * 1000:.0f}); the broken edit shown as main.lua:{broken_line}; "
              f"screenshot {a.screenshot}")
    finally:
        for proc in procs:
            proc.kill()
            proc.wait()
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
