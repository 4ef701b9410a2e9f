#!/usr/bin/env python3
"""FOLLOW benchmark: runs sets of simulated tours through `cicerone-cli simulate` and sums
their reports (docs/people.md quotes its tables).

Sets:
  standard  museum main, survey, room_d, corridor with seeds 1-10; corridor world corridor and
            one_way with seeds 1-5 (50 closed-loop tours)
  fresh     the four museum tours with seeds 11-25 (60 tours)
  guided    the guided session (--ham), seeds 1-10
  replay    the standard tours recorded (--record), then tracked again scan by scan
            (`people --log --online`): the tracker alone, on identical scans

Usage: follow_tours.py CLI [--sets standard,fresh,guided,replay] [--jobs 2] [--out DIR]
       [--list]   (also print one line per tour)
Each tour's report (JSON), trace (CSV) and console output stay in DIR.
"""
import argparse
import concurrent.futures
import csv
import glob
import json
import math
import os
import subprocess
import sys
from collections import Counter

MUSEUM_TOURS = ["main", "survey", "room_d", "corridor"]
CORRIDOR_TOURS = ["corridor", "one_way"]


def tours(set_name):
    if set_name in ("standard", "replay"):
        for seed in range(1, 11):
            for t in MUSEUM_TOURS:
                yield ("museum", t, seed)
            if seed <= 5:
                for t in CORRIDOR_TOURS:
                    yield ("corridor", t, seed)
    elif set_name == "fresh":
        for seed in range(11, 26):
            for t in MUSEUM_TOURS:
                yield ("museum", t, seed)
    elif set_name == "guided":
        for seed in range(1, 11):
            yield ("museum", "ham", seed)
    else:
        raise SystemExit(f"unknown set {set_name}")


def run_tour(cli, out, world, tour, seed, record):
    name = f"{world}-{tour}-{seed}"
    base = os.path.join(out, name)
    cmd = [cli, "simulate", "--world", world, "--seed", str(seed), "--report", base + ".json",
           "--trace", base + ".csv"]
    cmd += ["--ham"] if tour == "ham" else ["--tour", tour, "--follow"]
    if record:
        cmd += ["--record", base + ".clf"]
    with open(base + ".txt", "w") as console:
        subprocess.run(cmd, stdout=console, stderr=subprocess.STDOUT, check=True)
    if not record:
        return name, None
    replay = subprocess.run([cli, "people", "--log", base + ".clf", "--truth", base + ".clf.truth.csv",
                             "--online", "--out", os.devnull], capture_output=True, text=True, check=True)
    return name, replay.stdout


def out_of_band(trace):
    """Steps out of the 1-2.5 m band after acquisition, by FOLLOW's state and side."""
    counts, steps, acquired = Counter(), 0, False
    with open(trace) as f:
        for r in csv.DictReader(f):
            acquired = acquired or r["state"] == "following"
            if not acquired or r["state"].startswith("completion"):
                continue
            steps += 1
            d = math.hypot(float(r["robot_x"]) - float(r["curator_x"]), float(r["robot_y"]) - float(r["curator_y"]))
            if not 1.0 <= d <= 2.5:
                counts[(r["state"], "near" if d < 1.0 else "far")] += 1
    return counts, steps


def parse_replay(text):
    got = {"all": 0, "curator": 0, "error": 0.0}
    for line in text.splitlines():
        parts = line.split()
        if line.startswith("identity:"):
            got["all"] = int(parts[1])
        elif line.startswith("person 0:"):
            got["curator"] = int(parts[2])
        elif line.startswith("position error:"):
            got["error"] = float(parts[3])
    return got


def summarise(set_name, out, names, replays, listing):
    reports = {n: json.load(open(os.path.join(out, n + ".json"))) for n in names}
    band = [r["distance_to_curator"]["within_band_fraction"] for r in reports.values()]
    walked = sum(r["curator_walked_m"] for r in reports.values())
    switches = sum(r["identity_switches_curator"] for r in reports.values())
    precision = sum(r["detection"]["precision"] for r in reports.values()) / len(reports)
    recall = sum(r["detection"]["recall"] for r in reports.values()) / len(reports)
    oob, steps = Counter(), 0
    for n in names:
        c, s = out_of_band(os.path.join(out, n + ".csv"))
        oob.update(c)
        steps += s
    print(f"== {set_name}: {len(reports)} tours in {out}")
    if listing:
        for n in names:
            r = reports[n]
            print(f"  {n:24s} finished {str(r['tour_finished']):5s} band {100 * r['distance_to_curator']['within_band_fraction']:5.1f} % "
                  f"switches {r['identity_switches_curator']} comebacks {r['curator_comebacks']} collisions {r['collisions']}")
    print(f"  finished {sum(r['tour_finished'] for r in reports.values())} of {len(reports)}, "
          f"collisions {sum(r['collisions'] for r in reports.values())}")
    print(f"  in the 1-2.5 m band: mean of the tours {100 * sum(band) / len(band):.2f} %, "
          f"tours at 95 % or more {sum(b >= 0.95 for b in band)}")
    print(f"  curator identity switches {switches} over {walked:.0f} m ({100 * switches / max(walked, 1e-9):.2f} per 100 m)")
    print(f"  detection precision {precision:.4f}, recall {recall:.4f} (means over the tours)")
    print("  out of the band, share of the time after acquisition: " +
          ", ".join(f"{s} {side} {100 * v / max(steps, 1):.2f} %" for (s, side), v in oob.most_common()))
    if set_name == "guided":
        errors = [n["position_error"] for r in reports.values() for n in r.get("nodes", []) if n.get("type") == "U"]
        if errors:
            print(f"  U-nodes {len(errors)}: error mean {sum(errors) / len(errors):.3f} m, max {max(errors):.3f} m, "
                  f"over 0.10 m: {sum(e > 0.10 for e in errors)}")
    if replays:
        got = [parse_replay(t) for t in replays.values()]
        print(f"  replayed (people --online): all people's switches {sum(g['all'] for g in got)}, the curator's "
              f"{sum(g['curator'] for g in got)}, mean position error {sum(g['error'] for g in got) / len(got):.4f} m")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cli")
    ap.add_argument("--sets", default="standard,fresh,guided")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="/tmp/follow_tours")
    ap.add_argument("--list", action="store_true")
    args = ap.parse_args()
    cli = os.path.abspath(args.cli)
    for set_name in args.sets.split(","):
        out = os.path.join(args.out, set_name)
        os.makedirs(out, exist_ok=True)
        for stale in glob.glob(os.path.join(out, "*")):
            os.remove(stale)
        record = set_name == "replay"
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            futures = [pool.submit(run_tour, cli, out, w, t, s, record) for w, t, s in tours(set_name)]
            results = [f.result() for f in futures]
        names = [n for n, _ in results]
        replays = {n: text for n, text in results if text is not None}
        summarise(set_name, out, names, replays, args.list)
        sys.stdout.flush()


if __name__ == "__main__":
    main()
