#!/usr/bin/env python3
"""Match figures: a series of seeded `trot match` runs, the Lua team against a chosen
opponent (default the built-in chaser), and what they show. By default the Lua team plays red
in the odd-numbered matches of the series and blue in the others (--lua-colour), since the two
colours defend different ends:

  * the result of every match and the series (wins, draws, losses, goals);
  * crowding: the share of track samples (every 100 ms from the first kick-off on) in which at
    most two Lua robots are within 50 cm of the ball (all robots, too);
  * the Lua team's self-localisation in each match (summary.json `localization`: mean, median
    and heading error against the simulator's truth), and pooled over the series;
  * the Lua behaviour tick time per robot (p50, p99, max, from the firmware's `lua` stats,
    which every robot logs when it stops: behavior.lua.log_stats_at_exit), wall and thread CPU,
    errors and budget aborts.

    python3 tools/match_figures.py --trot build/play/bin/trot --matches 3 --minutes 2
    python3 tools/match_figures.py --trot build/play/bin/trot --matches 3 --minutes 2 --team-loss 1
    python3 tools/match_figures.py --trot build/host/bin/trot --matches 10 --minutes 10 --jobs 2 --threads 1

The Lua wall-clock tick budget is raised to --tick-wall-us (default 200 ms) so that preemption on
a loaded shared host does not abort ticks (aborts are still counted and printed). Exit status 0;
the figures are for the README, the ctest asserts only what holds reliably.
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import re
import statistics
import subprocess
import sys

FIRST_PLAYING_S = 8.0  # initial 1 s + ready 5 s + set 2 s
NEAR_MM = 500.0
STATS = re.compile(r"lua stats at exit \(team (\d+) player (\d+)\): (\{.*\})")


def crowding(track_path, team_robots, all_robots):
    samples = own_ok = all_ok = 0
    with open(track_path) as f:
        for row in csv.DictReader(f):
            if float(row["t_s"]) < FIRST_PLAYING_S:
                continue
            bx, by = float(row["ball_x"]), float(row["ball_y"])

            def near(i):
                return math.hypot(float(row[f"r{i}_x"]) - bx, float(row[f"r{i}_y"]) - by) < NEAR_MM
            samples += 1
            own_ok += sum(near(i) for i in team_robots) <= 2
            all_ok += sum(near(i) for i in all_robots) <= 2
    return samples, own_ok, all_ok


def lua_colour(args, index):
    if args.lua_colour != "alternate":
        return args.lua_colour
    return "red" if index % 2 == 0 else "blue"


def run_match(args, seed, out, colour):
    strategies = {"red": "lua", "blue": args.opponent} if colour == "red" else {"red": args.opponent, "blue": "lua"}
    cmd = [args.trot, "match", "--seed", str(seed), "--minutes", str(args.minutes), "--out", out,
           "--players", str(args.players), "--red-strategy", strategies["red"], "--blue-strategy", strategies["blue"],
           "--team-loss", str(args.team_loss),
           "--set", f"behavior.lua.tick_wall_us={args.tick_wall_us}",
           "--set", "behavior.lua.log_stats_at_exit=true"]
    for s in args.set:
        cmd += ["--set", s]
    if args.threads > 0:
        cmd += ["--threads", str(args.threads)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed ({p.returncode}):\n{p.stderr[-2000:]}")
    lua = []
    for line in (p.stderr + p.stdout).splitlines():
        m = STATS.search(line)
        if m:
            j = json.loads(m.group(3))
            j["team"], j["player"] = int(m.group(1)), int(m.group(2))
            lua.append(j)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    return summary, lua


def row(seed, colour, out, summary, lua, n, totals, lua_all):
    them = "blue" if colour == "red" else "red"
    r, b = summary["score"][colour], summary["score"][them]
    og = sum(1 for g in summary["goals"] if g["team"] == colour and g["own_goal"])
    kicks = {"red": 0, "blue": 0}
    for robot in summary["robots"]:
        kicks[robot["team"]] += robot["kicks"]
    # Track columns: red robots first (0..n-1), then blue; team numbers red 1, blue 2.
    lua_robots = list(range(n)) if colour == "red" else list(range(n, 2 * n))
    s, o, a = crowding(os.path.join(out, "track.csv"), lua_robots, list(range(2 * n)))
    for key, value in (("gf", r), ("ga", b), ("own", og), ("wins", r > b), ("draws", r == b), ("losses", r < b),
                       ("samples", s), ("own_ok", o), ("all_ok", a)):
        totals[key] += int(value)
    lua_all += [j for j in lua if j["team"] == (1 if colour == "red" else 2)]
    loc = summary.get("localization", {}).get(colour)
    if loc:
        totals["loc"].append(loc)
    print(f"| {seed} | {colour} | {r} | {b} | {og} | {kicks[colour]} | {kicks[them]} | {100.0 * o / max(1, s):.1f} % | "
          f"{100.0 * a / max(1, s):.1f} % | {summary.get('realtime_factor', 0):.2f}x |", flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--trot", default="build/play/bin/trot")
    ap.add_argument("--matches", type=int, default=3)
    ap.add_argument("--minutes", type=float, default=2.0)
    ap.add_argument("--seed", type=int, default=1, help="first seed; match i uses seed + i")
    ap.add_argument("--players", type=int, default=4)
    ap.add_argument("--opponent", default="chaser", choices=["chaser", "lua"])
    ap.add_argument("--lua-colour", default="alternate", choices=["alternate", "red", "blue"])
    ap.add_argument("--team-loss", type=float, default=0.0)
    ap.add_argument("--tick-wall-us", type=int, default=200000)
    ap.add_argument("--out", default="match_figures_out")
    ap.add_argument("--set", action="append", default=[], help="extra firmware config override")
    ap.add_argument("--jobs", type=int, default=1, help="matches run side by side")
    ap.add_argument("--threads", type=int, default=0, help="trot match --threads (0: its default)")
    args = ap.parse_args()

    n = args.players
    totals = dict.fromkeys(("wins", "draws", "losses", "gf", "ga", "own", "samples", "own_ok", "all_ok"), 0)
    totals["loc"] = []
    lua_all = []
    print(f"Lua ({args.lua_colour}) vs {args.opponent}: {args.matches} matches of {args.minutes} min, "
          f"team-message loss {args.team_loss:g}, seeds {args.seed}..{args.seed + args.matches - 1}")
    print("| seed | Lua colour | Lua | opponent | own goals for Lua | Lua kicks | opponent kicks | <= 2 Lua robots within 50 cm | <= 2 robots within 50 cm | realtime |")
    print("| ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    seeds = [args.seed + i for i in range(args.matches)]
    colours = {seed: lua_colour(args, i) for i, seed in enumerate(seeds)}
    outs = {seed: os.path.join(args.out, f"seed{seed}") for seed in seeds}
    for out in outs.values():
        os.makedirs(out, exist_ok=True)
    # Matches are independent and each is deterministic in its seed, so they may run side by
    # side (--jobs); rows are printed in seed order as each one's turn comes.
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = {seed: pool.submit(run_match, args, seed, outs[seed], colours[seed]) for seed in seeds}
        for seed in seeds:
            out = outs[seed]
            summary, lua = futures[seed].result()
            row(seed, colours[seed], out, summary, lua, n, totals, lua_all)
    wins, draws, losses, gf, ga, own, samples, own_ok, all_ok = (
        totals[k] for k in ("wins", "draws", "losses", "gf", "ga", "own", "samples", "own_ok", "all_ok"))
    print(f"series: Lua {wins} wins, {draws} draws, {losses} losses; goals {gf} : {ga} "
          f"({own} of the Lua goals were own goals of the opponent)")
    print(f"at most two Lua robots within 50 cm of the ball: {100.0 * own_ok / max(1, samples):.1f} % of "
          f"{samples} samples (all robots: {100.0 * all_ok / max(1, samples):.1f} %)")
    if totals["loc"]:
        locs = totals["loc"]
        n_loc = sum(l["samples"] for l in locs)
        pooled = sum(l["mean_mm"] * l["samples"] for l in locs) / max(1, n_loc)
        heading = sum(l["heading_mean_deg"] * l["samples"] for l in locs) / max(1, n_loc)
        per_match = ", ".join(f"{l['mean_mm']:.0f}" for l in locs)
        print(f"Lua team self-localisation: mean error per match {per_match} mm; "
              f"pooled mean {pooled:.0f} mm, median of the match medians {statistics.median(l['median_mm'] for l in locs):.0f} mm, "
              f"heading {heading:.1f} deg ({n_loc} samples)")
    if lua_all:
        p50 = [j["tick_us_p50"] for j in lua_all]
        p99 = [j["tick_us_p99"] for j in lua_all]
        mx = [j["tick_us_max"] for j in lua_all]
        if "tick_cpu_us_p50" in lua_all[0]:
            c50 = [j["tick_cpu_us_p50"] for j in lua_all]
            c99 = [j["tick_cpu_us_p99"] for j in lua_all]
            cmx = [j["tick_cpu_us_max"] for j in lua_all]
            print(f"Lua tick (thread CPU, per robot over each match): p50 median {statistics.median(c50):.0f} us "
                  f"(max {max(c50):.0f}), p99 median {statistics.median(c99):.0f} us (max {max(c99):.0f}), "
                  f"worst tick {max(cmx):.0f} us")
        if "gc_cpu_us_p50" in lua_all[0]:
            g99 = [j["gc_cpu_us_p99"] for j in lua_all]
            gmx = [j["gc_cpu_us_max"] for j in lua_all]
            print(f"Lua GC step between ticks (thread CPU, per robot): p99 median {statistics.median(g99):.0f} us "
                  f"(max {max(g99):.0f}), worst pause {max(gmx):.0f} us "
                  f"(wall worst {max(j['gc_us_max'] for j in lua_all):.0f} us)")
        print(f"Lua tick (wall, per robot over each match): p50 median {statistics.median(p50):.0f} us "
              f"(max {max(p50):.0f}), p99 median {statistics.median(p99):.0f} us (max {max(p99):.0f}), "
              f"worst tick {max(mx):.0f} us; ticks {sum(j['ticks'] for j in lua_all)}, "
              f"errors {sum(j['errors'] for j in lua_all)}, budget aborts {sum(j['budget_aborts'] for j in lua_all)}, "
              f"heap peak {max(j['heap_kib_peak'] for j in lua_all):.0f} KiB")
    else:
        print("no lua stats found (is behavior.lua.log_stats_at_exit known to this build?)")


if __name__ == "__main__":
    main()
