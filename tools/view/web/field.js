// The field canvas: carpet, lines, goals and beacons from /api/info's field, then per robot its
// true pose (filled, numbered, with its role), its believed pose and ball (hollow, joined to the
// truth by a thin line, so a localisation error shows as a long line), and the kick it plans.
"use strict";

const COLOURS = {
  none: "#000", white: "#fff", green: "#2e8b3a", dark_blue: "#1f4fbf", light_blue: "#6bc3ff",
  orange: "#ff8c1a", yellow: "#f2d600", red: "#e03030", pink: "#ff6fc8", black: "#111",
};
const TEAM = { red: "#ff5050", blue: "#4aa3ff" };
const ROLE_LETTER = { none: "", goalie: "G", attacker: "A", supporter: "S", defender: "D" };
const INTENTION = { 0: "", 1: "kick", 2: "dribble" };

class FieldView {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext("2d");
    this.field = null;
    this.hits = [];  // [index, px, py] of the robots last drawn, for clicks
  }

  setField(field) {
    this.field = field;
    const w = field.length + 2 * field.fringe_end;
    const h = field.width + 2 * field.fringe_side;
    this.scale = Math.min(this.canvas.width / w, this.canvas.height / h);
  }

  px(x) { return this.canvas.width / 2 + x * this.scale; }
  py(y) { return this.canvas.height / 2 - y * this.scale; }

  drawCarpet() {
    const f = this.field, c = this.ctx;
    c.fillStyle = "#23632f";
    c.fillRect(0, 0, this.canvas.width, this.canvas.height);
    c.strokeStyle = "#fff";
    c.lineWidth = Math.max(1, f.line_width * this.scale);
    for (const [x1, y1, x2, y2] of f.lines) {
      c.beginPath();
      c.moveTo(this.px(x1), this.py(y1));
      c.lineTo(this.px(x2), this.py(y2));
      c.stroke();
    }
    c.beginPath();
    c.arc(this.px(0), this.py(0), f.center_circle / 2 * this.scale, 0, 2 * Math.PI);
    c.stroke();
    for (const g of f.goals) {
      const sign = g.x < 0 ? -1 : 1;
      c.fillStyle = COLOURS[g.colour] || "#888";
      const x0 = this.px(g.x), x1 = this.px(g.x + sign * g.depth);
      c.fillRect(Math.min(x0, x1), this.py(g.width / 2), Math.abs(x1 - x0), g.width * this.scale);
    }
    for (const b of f.beacons) {
      const r = Math.max(4, 60 * this.scale);
      c.fillStyle = COLOURS[b.top] || "#888";
      c.beginPath();
      c.arc(this.px(b.x), this.py(b.y), r, Math.PI, 2 * Math.PI);
      c.fill();
      c.fillStyle = COLOURS[b.bottom] || "#888";
      c.beginPath();
      c.arc(this.px(b.x), this.py(b.y), r, 0, Math.PI);
      c.fill();
    }
  }

  drawBall(x, y, hollow) {
    const c = this.ctx, r = Math.max(3, this.field.ball_diameter / 2 * this.scale);
    c.beginPath();
    c.arc(this.px(x), this.py(y), r, 0, 2 * Math.PI);
    if (hollow) {
      c.strokeStyle = COLOURS.orange;
      c.lineWidth = 1.5;
      c.stroke();
    } else {
      c.fillStyle = COLOURS.orange;
      c.fill();
    }
  }

  drawRobotBody(x, y, theta, colour, hollow, label) {
    const c = this.ctx, r = Math.max(6, 110 * this.scale);
    const X = this.px(x), Y = this.py(y);
    c.beginPath();
    c.arc(X, Y, r, 0, 2 * Math.PI);
    c.lineWidth = 2;
    if (hollow) {
      c.setLineDash([3, 3]);
      c.strokeStyle = colour;
      c.stroke();
      c.setLineDash([]);
    } else {
      c.fillStyle = colour;
      c.fill();
    }
    c.beginPath();
    c.moveTo(X, Y);
    c.lineTo(X + 1.6 * r * Math.cos(theta), Y - 1.6 * r * Math.sin(theta));
    c.strokeStyle = hollow ? colour : "#fff";
    c.stroke();
    if (label) {
      c.fillStyle = "#fff";
      c.font = "bold 12px sans-serif";
      c.textAlign = "center";
      c.fillText(label, X, Y - r - 4);
    }
    return [X, Y];
  }

  drawPlan(robot) {
    if (!robot.live || !robot.kick_target || !(robot.chasing || robot.intention)) return;
    const from = robot.believed.ball, to = robot.kick_target, c = this.ctx;
    c.beginPath();
    c.moveTo(this.px(from.x), this.py(from.y));
    c.lineTo(this.px(to.x), this.py(to.y));
    c.setLineDash([8, 4]);
    c.strokeStyle = TEAM[robot.team];
    c.lineWidth = 2;
    c.stroke();
    c.setLineDash([]);
    c.beginPath();
    c.arc(this.px(to.x), this.py(to.y), 5, 0, 2 * Math.PI);
    c.stroke();
  }

  drawBelief(robot, truth, options) {
    if (!robot.believed) return;
    const p = robot.believed.pose, c = this.ctx, colour = TEAM[robot.team];
    if (options.beliefs) {
      if (truth) {
        c.beginPath();
        c.moveTo(this.px(truth.x), this.py(truth.y));
        c.lineTo(this.px(p.x), this.py(p.y));
        c.strokeStyle = colour;
        c.lineWidth = 1;
        c.stroke();
      }
      this.drawRobotBody(p.x, p.y, p.theta, colour, true, null);
    }
    if (options.balls && robot.believed.ball) this.drawBall(robot.believed.ball.x, robot.believed.ball.y, true);
  }

  robotLabel(robot, truth) {
    let label = robot.team[0].toUpperCase() + robot.player;
    if (robot.live) label += " " + (ROLE_LETTER[robot.role] || "") + (INTENTION[robot.intention] ? " " + INTENTION[robot.intention] : "");
    if (truth && truth.penalty !== "none") label += " [" + truth.penalty + " " + truth.penalty_s + "s]";
    if (truth && truth.fallen) label += " fallen";
    return label;
  }

  // Returns the number of robots drawn (the page exposes it for tests).
  draw(state, options, selected) {
    if (!this.field) return 0;
    this.drawCarpet();
    this.hits = [];
    let drawn = 0;
    state.robots.forEach((robot, i) => {
      const truth = robot.truth;
      if (options.plans) this.drawPlan(robot);
      this.drawBelief(robot, truth, options);
      const pose = truth || (robot.believed ? robot.believed.pose : null);
      if (!pose || (truth && truth.removed && truth.penalty === "none")) return;
      const colour = truth && truth.penalty !== "none" ? "#888" : TEAM[robot.team];
      const [X, Y] = this.drawRobotBody(pose.x, pose.y, pose.theta, colour, false, this.robotLabel(robot, truth));
      if (i === selected) {
        this.ctx.beginPath();
        this.ctx.arc(X, Y, Math.max(10, 170 * this.scale), 0, 2 * Math.PI);
        this.ctx.strokeStyle = "#ff0";
        this.ctx.lineWidth = 2;
        this.ctx.stroke();
      }
      this.hits.push([i, X, Y]);
      drawn++;
    });
    if (state.ball) this.drawBall(state.ball.x, state.ball.y, false);
    return drawn;
  }

  // The index of the robot drawn nearest to the click, or -1.
  robotAt(event) {
    const rect = this.canvas.getBoundingClientRect();
    const x = (event.clientX - rect.left) * this.canvas.width / rect.width;
    const y = (event.clientY - rect.top) * this.canvas.height / rect.height;
    let best = -1, bestD = 30 * 30;
    for (const [i, X, Y] of this.hits) {
      const d = (X - x) ** 2 + (Y - y) ** 2;
      if (d < bestD) { best = i; bestD = d; }
    }
    return best;
  }
}
