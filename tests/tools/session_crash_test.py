#!/usr/bin/env python3
"""Crash test of the session store (issue #8): kill -9 the CLI in the middle of a simulated
guided tour, again and again; every reopened session must hold every message that was handed
to the journal more than one second before the kill, and must open.

usage: session_crash_test.py CICERONE_CLI WORK_DIR [ROUNDS]"""
import os, random, signal, sqlite3, subprocess, sys, time

cli, work = sys.argv[1], sys.argv[2]
rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 5
os.makedirs(work, exist_ok=True)
rng = random.Random(8)
failures = 0
for round_ in range(rounds):
    path = os.path.join(work, f"crash{round_}.cicerone")
    for suffix in ("", "-wal", "-shm"):
        if os.path.exists(path + suffix):
            os.remove(path + suffix)
    proc = subprocess.Popen([cli, "simulate", "--ham", "--session", path, "--journal-progress"],
                            stdout=subprocess.PIPE, text=True, bufsize=1)
    kill_after = rng.uniform(2.0, 8.0)
    seen = []  # (wall time, records queued)
    start = time.monotonic()
    os.set_blocking(proc.stdout.fileno(), False)
    buffer = ""
    while time.monotonic() - start < kill_after and proc.poll() is None:
        try:
            chunk = proc.stdout.read()
        except (BlockingIOError, TypeError):
            chunk = None
        if chunk:
            buffer += chunk
            *lines, buffer = buffer.split("\n")
            now = time.monotonic()
            for line in lines:
                if line.startswith("journal queued "):
                    seen.append((now, int(line.split()[2])))
        time.sleep(0.02)
    killed_at = time.monotonic()
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    old = [q for (t, q) in seen if t < killed_at - 1.0]
    must_have = max(old) if old else 0
    info = subprocess.run([cli, "session", path, "--verify"], capture_output=True, text=True)
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    have = db.execute("SELECT count(*) FROM journal").fetchone()[0]
    gaps = db.execute("SELECT count(*) FROM journal a WHERE a.seq > 1 AND NOT EXISTS "
                      "(SELECT 1 FROM journal b WHERE b.seq = a.seq - 1)").fetchone()[0]
    db.close()
    ok = info.returncode == 0 and have >= must_have and gaps == 0 and must_have > 0
    print(f"round {round_}: killed after {kill_after:.1f} s; {must_have} records queued > 1 s before "
          f"the kill, {have} in the file, {gaps} gaps; reopen {'ok' if info.returncode == 0 else 'FAILED'}"
          f"{'' if ok else '  <-- FAIL'}")
    if info.returncode != 0:
        print(info.stdout, info.stderr)
    failures += not ok
print(f"{rounds - failures} of {rounds} rounds held everything older than 1 s")
sys.exit(1 if failures else 0)
