#!/usr/bin/env python3
"""The guided museum tour with map completion (issues #5, #6), judged from its JSON report.

Runs `cicerone-cli simulate --world museum --ham --complete --report REPORT` and checks what
the session must give, whatever path the robot took (how many R-nodes it made depends on it):
the tour finishes without a collision; 7 U-nodes, each within 0.10 m of where the curator
stood, each with its 8 views and 8 images; no spacing stretch outside the rules but at most one, no turn
over 20 degrees without a node; the completion drive ends, touches nothing, and revisits all
R-nodes but at most two, with their 8 views, back within 0.2 m (mean) of where they were made.

usage: ham_tour_check.py CICERONE_CLI REPORT_JSON"""
import json, subprocess, sys

cli, report_path = sys.argv[1], sys.argv[2]
run = subprocess.run([cli, "simulate", "--world", "museum", "--ham", "--complete", "--report", report_path],
                     stdout=subprocess.PIPE, text=True)
print(run.stdout)
if run.returncode != 0:
    sys.exit(f"simulate failed with exit code {run.returncode}")
with open(report_path) as f:
    r = json.load(f)
s, c = r["summary"], r.get("completion", {})
u_nodes = [n for n in r["nodes"] if n["type"] == "U"]
checks = [
    ("tour finished", r["tour_finished"]),
    ("no collision while following", r["collisions"] == 0),
    ("7 U-nodes", s["u_nodes"] == 7),
    (f"U-nodes within 0.10 m (max {s['u_max_position_error']:.3f} m)", s["u_max_position_error"] < 0.10),
    ("every U-node looked around with 8 views and 8 images",
     all(n.get("look_around", {}).get("views") == 8 and n.get("look_around", {}).get("images") == 8
         for n in u_nodes)),
    (f"at most one stretch outside the spacing rules ({s['spacing_violations']})", s["spacing_violations"] <= 1),
    (f"no turn over 20 degrees without a node ({s['turns_missed']})", s["turns_missed"] == 0),
    ("completion done", c.get("phase") == "done"),
    (f"completion drive touched nothing ({c.get('collisions')})", c.get("collisions") == 0),
    (f"R-nodes revisited: {c.get('r_nodes_revisited')} of {c.get('r_nodes')}",
     c.get("r_nodes", 0) >= 10 and c.get("r_nodes_revisited", 0) >= c["r_nodes"] - 2),
    (f"R-nodes with all 8 views: {c.get('r_nodes_with_8_views')} of {c.get('r_nodes')}",
     c.get("r_nodes_with_8_views", 0) >= c.get("r_nodes", 0) - 2),
    (f"back within 0.2 m of where they were made (mean {c.get('return_error_mean', 1.0):.3f} m)",
     c.get("return_error_mean", 1.0) < 0.2),
]
failed = [name for name, ok in checks if not ok]
for name, ok in checks:
    print(("ok      " if ok else "FAILED  ") + name)
if failed:
    sys.exit(f"{len(failed)} of {len(checks)} checks failed ({report_path})")
print(f"all {len(checks)} checks passed")
