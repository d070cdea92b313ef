// The robot panel (behaviour path, last Lua error with file:line and traceback, reloads, tick
// time, team messages), the list of reloads and errors, and the chosen robot's camera.
"use strict";

function escapeHtml(text) {
  return String(text).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);
}

function fixed(v, digits) { return typeof v === "number" ? v.toFixed(digits) : "-"; }

// "#abc" or "#aabbcc" as [r, g, b].
function rgbOf(hex) {
  const six = hex.length === 4 ? "#" + [...hex.slice(1)].map((c) => c + c).join("") : hex;
  return [1, 3, 5].map((i) => parseInt(six.substr(i, 2), 16));
}

function row(name, value) { return "<tr><td>" + name + "</td><td>" + value + "</td></tr>"; }

function placeOf(error) { return error.file ? error.file + ":" + error.line : "?"; }

function panelHtml(robot) {
  let html = "<h3 id=\"panel-robot\" class=\"" + robot.team + "\">" + escapeHtml(robot.name) + "</h3>";
  const t = robot.truth;
  if (t) html += "<table>" + row("true pose", fixed(t.x, 0) + ", " + fixed(t.y, 0) + " mm, " + fixed(t.theta * 180 / Math.PI, 0) + "°") +
    row("penalty", escapeHtml(t.penalty) + (t.penalty !== "none" ? " (" + t.penalty_s + " s)" : "")) + "</table>";
  if (!robot.live && robot.believed) {
    const p = robot.believed.pose;
    return html + "<table>" + row("believed pose", fixed(p.x, 0) + ", " + fixed(p.y, 0) + " mm, " + fixed(p.theta * 180 / Math.PI, 0) +
      "°, confidence " + fixed(p.confidence, 2)) + (t ? row("error", fixed(Math.hypot(p.x - t.x, p.y - t.y), 0) + " mm") : "") +
      "</table><p>A replay holds the poses only: no behaviour, messages or camera.</p>";
  }
  if (!robot.live) return html + "<p>No beliefs here: " + (t && t.external ? "its firmware runs in another process." : "not started yet.") + "</p>";
  const b = robot.behavior, p = robot.believed.pose, m = robot.messages;
  html += "<table>" +
    row("behaviour", "<span id=\"panel-path\">" + escapeHtml(b.path || b.running) + "</span>" + (b.safe_mode ? " <b>(safe mode)</b>" : "")) +
    row("state", escapeHtml(b.state)) +
    row("role", escapeHtml(robot.role) + (robot.chasing ? ", chasing" : "")) +
    row("reloads", "<span id=\"panel-reloads\">" + b.reloads + "</span>, rejected " + b.reload_failures + ", failed ticks " + b.tick_errors) +
    row("tick", fixed(b.tick_us, 0) + " µs (cycle " + fixed(robot.cycle_us, 0) + " µs)") +
    row("believed pose", fixed(p.x, 0) + ", " + fixed(p.y, 0) + " mm, " + fixed(p.theta * 180 / Math.PI, 0) + "°, confidence " + fixed(p.confidence, 2)) +
    row("believed ball", fixed(robot.believed.ball.x, 0) + ", " + fixed(robot.believed.ball.y, 0) + " mm, seen " + fixed(robot.believed.ball.age_s, 1) + " s ago") +
    row("sees", (robot.percepts.ball.seen ? "the ball, " : "") + robot.percepts.landmarks + " landmarks, " + robot.percepts.players +
      " players, " + robot.percepts.line_points + " line points") +
    row("motion", escapeHtml(robot.motion.kind) + (robot.motion.name ? " " + escapeHtml(robot.motion.name) : "")) +
    row("game", escapeHtml(robot.game.state) + (robot.game.penalized ? ", penalised" : "") + ", budget " + robot.game.message_budget) +
    row("messages", "sent " + m.sent + ", heard " + m.heard) + "</table>";
  if (m.mates.length) {
    html += "<table><tr><td>heard from</td><td>role, pose, ball distance, age</td></tr>";
    for (const mate of m.mates)
      html += row("player " + mate.player, escapeHtml(mate.role) + ", " + fixed(mate.pose.x, 0) + ", " + fixed(mate.pose.y, 0) +
        " mm, " + fixed(mate.ball_distance_mm, 0) + " mm, " + fixed(mate.age_s, 1) + " s");
    html += "</table>";
  }
  if (b.last_error)
    html += "<p>last error at <span id=\"panel-error-place\">" + escapeHtml(placeOf(b.last_error)) + "</span></p><pre id=\"panel-error\">" +
      escapeHtml(b.last_error.text) + "</pre>";
  return html;
}

class RobotPanel {
  constructor(onChoose) {
    this.list = document.getElementById("robot-list");
    this.panel = document.getElementById("robot-panel");
    this.events = document.getElementById("events");
    this.onChoose = onChoose;
    this.names = "";
    this.seen = [];  // per robot: reloads, errors
    this.lastReloadSeenMs = 0;  // Date.now() when a reload last showed (the reload-time figure reads it)
    this.lastErrorSeenMs = 0;
  }

  updateList(robots, selected) {
    const names = robots.map((r) => r.name).join(",");
    if (names !== this.names) {
      this.names = names;
      this.list.innerHTML = "";
      robots.forEach((r, i) => {
        const button = document.createElement("button");
        button.textContent = r.name;
        button.className = r.team;
        button.onclick = () => this.onChoose(i);
        this.list.appendChild(button);
      });
    }
    [...this.list.children].forEach((b, i) => b.classList.toggle("active", i === selected));
  }

  addEvent(text, isError) {
    const item = document.createElement("li");
    item.textContent = text;
    if (isError) item.className = "error";
    this.events.prepend(item);
    while (this.events.children.length > 200) this.events.lastChild.remove();
  }

  // A new reload or error of any robot goes on the list (the first state only sets the baseline).
  watch(robots, timeS) {
    const now = Date.now();
    robots.forEach((r, i) => {
      if (!r.live) return;
      const b = r.behavior, seen = this.seen[i];
      this.seen[i] = { reloads: b.reloads, errors: b.errors };
      if (!seen) return;
      if (b.reloads !== seen.reloads) {
        this.addEvent(fixed(timeS, 1) + " s " + r.name + ": reloaded (" + b.reloads + "), running " + b.path, false);
        this.lastReloadSeenMs = now;
      }
      if (b.errors !== seen.errors && b.last_error) {
        const first = b.last_error.text.split("\n")[0];
        this.addEvent(fixed(timeS, 1) + " s " + r.name + ": error at " + placeOf(b.last_error) + ": " + first, true);
        this.lastErrorSeenMs = now;
      }
    });
  }

  show(robot) { this.panel.innerHTML = robot ? panelHtml(robot) : ""; }
}

// The camera frame of /api/camera (camera_frame.hpp): JSON marks, then RGBA, then classes.
class CameraView {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext("2d");
    this.busy = false;
  }

  async fetchFrame(robot, classes) {
    if (this.busy) return;
    this.busy = true;
    try {
      const response = await fetch("api/camera?robot=" + robot, { cache: "no-store" });
      if (response.ok) this.draw(new DataView(await response.arrayBuffer()), classes);
    } finally {
      this.busy = false;
    }
  }

  draw(view, classes) {
    const n = view.getUint32(0, true);
    const marks = JSON.parse(new TextDecoder().decode(new Uint8Array(view.buffer, 4, n)));
    const w = view.getUint16(4 + n, true), h = view.getUint16(6 + n, true);
    const rgba = new Uint8ClampedArray(view.buffer, 8 + n, w * h * 4);
    const cls = new Uint8Array(view.buffer, 8 + n + w * h * 4, w * h);
    const image = new ImageData(new Uint8ClampedArray(rgba), w, h);
    if (classes) {
      const table = Object.values(COLOURS).map(rgbOf);  // indexed by SymbolicColor code
      for (let i = 0; i < w * h; i++) {
        if (!cls[i]) continue;
        const [r, g, b] = table[cls[i]] || [0, 0, 0];
        image.data[i * 4] = (image.data[i * 4] + r) >> 1;
        image.data[i * 4 + 1] = (image.data[i * 4 + 1] + g) >> 1;
        image.data[i * 4 + 2] = (image.data[i * 4 + 2] + b) >> 1;
      }
    }
    if (this.canvas.width !== w || this.canvas.height !== h) { this.canvas.width = w; this.canvas.height = h; }
    this.ctx.putImageData(image, 0, 0);
    const style = { ball: COLOURS.orange, beacon: COLOURS.pink, goal: COLOURS.yellow, red_player: TEAM.red, blue_player: TEAM.blue, line: "#fff" };
    for (const m of marks) {
      this.ctx.strokeStyle = style[m.kind] || "#0f0";
      this.ctx.lineWidth = 1.5;
      this.ctx.beginPath();
      this.ctx.arc(m.px, m.py, m.r || (m.kind === "line" ? 1.5 : 5), 0, 2 * Math.PI);
      this.ctx.stroke();
    }
  }
}
