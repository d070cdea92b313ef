// The page's loop: /api/info once, then /api/state again as soon as the last one is drawn (at
// most every 50 ms); the controls post to /api/control (live) or /api/seek (replay).
"use strict";

const MIN_INTERVAL_MS = 50;
const CAMERA_INTERVAL_MS = 200;

const view = {
  info: null,
  state: null,
  selected: -1,
  updates: 0,          // states drawn since the page opened (tests read it)
  rate: 0,             // states drawn per second, over the last second
  field: new FieldView(document.getElementById("field")),
  camera: new CameraView(document.getElementById("camera")),
  panel: null,
};
window.trotView = view;
view.panel = new RobotPanel((i) => choose(i));

function options() {
  return {
    beliefs: document.getElementById("show-beliefs").checked,
    balls: document.getElementById("show-balls").checked,
    plans: document.getElementById("show-plans").checked,
  };
}

function choose(i) {
  view.selected = i;
  if (view.state) draw(view.state);
}

function clockText(s) {
  const t = Math.max(0, Math.round(s.secs_remaining));
  return "half " + s.half + "  " + Math.floor(t / 60) + ":" + String(t % 60).padStart(2, "0");
}

function drawHeader(s) {
  if (s.state) document.getElementById("state").textContent = s.state + (s.controls && s.controls.paused ? " (paused)" : "");
  if (!s.truth || !s.score) return;  // no referee: no score or clock
  document.getElementById("score-red").textContent = s.score.red;
  document.getElementById("score-blue").textContent = s.score.blue;
  document.getElementById("clock").textContent = clockText(s);
}

function drawControls(c) {
  if (!c) return;
  document.getElementById("pause").textContent = c.paused ? "resume" : "pause";
  document.getElementById("play").textContent = c.paused ? "play" : "pause";
  for (const b of document.querySelectorAll("button.speed")) {
    const speed = b.dataset.speed === "max" ? 0 : Number(b.dataset.speed);
    b.classList.toggle("active", speed === c.speed);
  }
  if (view.info.mode === "replay") {
    const slider = document.getElementById("slider");
    if (document.activeElement !== slider) slider.value = view.state.time_s;
    document.getElementById("slider-time").textContent = view.state.time_s.toFixed(1) + " s";
  }
}

function draw(s) {
  const drawn = view.field.draw(s, options(), view.selected);
  view.field.canvas.dataset.robotsDrawn = drawn;
  drawHeader(s);
  drawControls(s.controls);
  view.panel.updateList(s.robots, view.selected);
  view.panel.show(s.robots[view.selected]);
}

async function getJson(path) {
  const response = await fetch(path, { cache: "no-store" });
  if (!response.ok) throw new Error(path + ": HTTP " + response.status);
  return response.json();
}

async function post(path) {
  const response = await fetch(path, { method: "POST" });
  if (!response.ok) view.panel.addEvent(path + ": " + (await response.text()), true);
}

function countUpdate() {
  view.updates++;
  const now = performance.now();
  view.stamps = (view.stamps || []).filter((t) => now - t < 1000);
  view.stamps.push(now);
  view.rate = view.stamps.length;
  document.getElementById("rate").textContent = view.rate + " updates/s";
}

async function poll() {
  const started = performance.now();
  try {
    const s = await getJson("api/state");
    const fetched = performance.now();
    view.state = s;
    view.panel.watch(s.robots, s.time_s);
    draw(s);
    countUpdate();
    view.fetchMs = fetched - started;  // the last update's request and its drawing (tests read them)
    view.drawMs = performance.now() - fetched;
  } catch (e) {
    document.getElementById("state").textContent = "no connection (" + e.message + ")";
  }
  setTimeout(poll, Math.max(0, MIN_INTERVAL_MS - (performance.now() - started)));
}

function pollCamera() {
  if (document.getElementById("show-camera").checked && view.selected >= 0)
    view.camera.fetchFrame(view.selected, document.getElementById("show-classes").checked).catch(() => {});
  setTimeout(pollCamera, CAMERA_INTERVAL_MS);
}

function wireControls() {
  const control = (cmd, value) => post("api/control?cmd=" + cmd + (value !== undefined ? "&value=" + value : ""));
  document.getElementById("pause").onclick = () => control(view.state && view.state.controls.paused ? "resume" : "pause");
  document.getElementById("play").onclick = () => control(view.state && view.state.controls.paused ? "resume" : "pause");
  document.getElementById("step").onclick = () => control("step", 1);
  for (const b of document.querySelectorAll("button.speed")) b.onclick = () => control("speed", b.dataset.speed);
  document.getElementById("slider").onchange = (e) => post("api/seek?t=" + e.target.value);
  view.field.canvas.onclick = (e) => {
    const i = view.field.robotAt(e);
    if (i >= 0) choose(i);
  };
}

async function start() {
  view.info = await getJson("api/info");
  document.body.className = view.info.mode + (view.info.controls === false ? " no-controls" : "");
  document.getElementById("title").textContent = view.info.title;
  view.field.setField(view.info.field);
  if (view.info.mode === "replay") document.getElementById("slider").max = view.info.duration_s;
  wireControls();
  poll();
  pollCamera();
}

start().catch((e) => { document.getElementById("state").textContent = "cannot start: " + e.message; });
