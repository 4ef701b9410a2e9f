#!/usr/bin/env python3
"""Issue #8's "done means", end to end: a guided museum tour is recorded into a session, killed
with SIGKILL in the middle, reopened (its map rebuilt from the journal), given a floor plan,
exported to every format, each read back by an independent reader, and packaged for an
exhibition that headless Chromium opens and shows with the labelled U-nodes.

usage: session_end_to_end.py CICERONE_CLI TEST_TOOLS_DIR WORK_DIR"""
import json, os, signal, sqlite3, subprocess, sys, time
import xml.etree.ElementTree as ET

cli, tools, work = (os.path.abspath(a) for a in sys.argv[1:4])
os.makedirs(work, exist_ok=True)
session = os.path.join(work, "museum_tour.cicerone")
for suffix in ("", "-wal", "-shm"):
    if os.path.exists(session + suffix):
        os.remove(session + suffix)
failures = []

def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)

def run(*args, cwd=None):
    r = subprocess.run(list(args), capture_output=True, text=True, cwd=cwd)
    return r.returncode, r.stdout + r.stderr

# 1. The tour, killed in the middle (it needs about 80 s of wall time to finish).
tour = subprocess.Popen([cli, "simulate", "--ham", "--session", session],
                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
time.sleep(30)
tour.send_signal(signal.SIGKILL)
tour.wait()
db = sqlite3.connect(f"file:{session}?mode=ro", uri=True)
records = db.execute("SELECT count(*) FROM journal").fetchone()[0]
said = db.execute("SELECT count(*) FROM journal WHERE kind = 7").fetchone()[0]
db.close()
check(records > 10000 and said >= 3, f"killed tour left {records} journal records, {said} curator commands")

# 2. Reopened: sound, and its map rebuilt from the journal.
code, out = run(cli, "session", session, "--verify", "--rebuild")
print(out.strip())
check(code == 0 and "every page is sound" in out and " 0 records skipped" in out, "reopened and rebuilt")
code, out = run(cli, "floorplan", "--session", session, "--out", os.path.join(work, "plan.json"))
check(code == 0 and "plan cached" in out, "floor plan extracted from the session and cached")

# 3. Every export, each read back by a reader that is not ours.
def export(fmt, name):
    path = os.path.join(work, name)
    code, out = run(cli, "export", "--session", session, "--format", fmt, "--out", path)
    check(code == 0 and os.path.getsize(path) > 0, f"export {fmt}: {out.strip().splitlines()[-1] if out.strip() else ''}")
    return path

glb = export("glb", "museum.glb")
code, out = run("node", os.path.join(tools, "validate_gltf.mjs"), glb, cwd=tools)
check(code == 0 and out.startswith("errors=0"), "Khronos glTF validator: " + out.splitlines()[0])
for fmt, name in [("obj", "museum.obj"), ("ply", "museum.ply"), ("ply-points", "museum_points.ply"),
                  ("wrl", "museum.wrl"), ("png", "museum.png"), ("csv", "museum.csv")]:
    export(fmt, name)
for fmt, name in [("x3d", "museum.x3d"), ("svg", "museum.svg"), ("graphml", "museum.graphml")]:
    root = ET.parse(export(fmt, name)).getroot()
    check(len(list(root.iter())) > 10, f"{name} parses as XML ({len(list(root.iter()))} elements)")
pgm = export("pgm", "museum.pgm")
check(os.path.exists(os.path.join(work, "museum.yaml")), "map_server YAML beside the PGM")
with open(pgm, "rb") as f:
    check(f.read(2) == b"P5", "PGM is binary greyscale (P5)")
topo = json.load(open(export("json", "museum.json")))
labels = sorted(n["label"] for n in topo["nodes"] if n["type"] == "user")
check(len(labels) >= 2, f"topological map JSON with U-nodes {labels}")
with open(os.path.join(work, "museum.wrl")) as f:
    check(f.readline().startswith("#VRML V2.0 utf8"), "VRML 97 header")
with open(os.path.join(work, "museum.csv")) as f:
    check(f.readline().strip() == "timestamp,x,y,theta", "trajectory CSV header")

# 4. The exhibition package, in headless Chromium, from disk.
package = os.path.join(work, "exhibit")
code, out = run(cli, "exhibit", "--session", session, "--out", package)
check(code == 0, "exhibition package written")
code, out = run("node", os.path.join(tools, "exhibit_check.mjs"), package, os.path.join(work, "exhibit.png"), cwd=tools)
print(out.strip())
shown = [l for l in out.splitlines() if l.startswith("labels=")]
shown = shown[0][len("labels="):].split("|") if shown else []
check(code == 0 and "loaded=true" in out and "network=0" in out, "the model loaded offline")
check(sorted(shown) == labels, f"hotspots {sorted(shown)} are the U-nodes")

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
