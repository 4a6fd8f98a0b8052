#!/usr/bin/env python3
"""Times whole hexafly commands one after the other on this machine (RUNS runs each, the wall
time of build/app/hexafly --headless ARGS --out TEMP --quiet), into the CSV docs/RESULTS.md
renders ("The cost of a report and of a study").

    scripts/bench_commands_csv.py OUT.csv RUNS "GROUP|LABEL|ARGS" ...

A row's speed-up is the first row of its group over it. Stop other work first: the times are
the machine's."""
import csv
import os
import shlex
import subprocess
import sys
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
PROGRAM = os.path.join(ROOT, "build", "app", "hexafly")


def time_once(args):
    with tempfile.TemporaryDirectory(prefix="hexafly-bench-") as tmp:
        out = os.path.join(tmp, "out")
        t0 = time.monotonic()
        res = subprocess.run([PROGRAM, "--headless"] + args + ["--out", out, "--quiet"], capture_output=True, text=True)
        wall = time.monotonic() - t0
    if res.returncode != 0:
        raise SystemExit(f"{PROGRAM} {' '.join(args)}: exit {res.returncode}: {res.stderr.strip()[-2000:]}")
    return wall


def median(values):
    v = sorted(values)
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def main(argv):
    if len(argv) < 3 or not argv[1].isdigit() or int(argv[1]) < 1:
        raise SystemExit(__doc__)
    out, runs, rows = argv[0], int(argv[1]), []
    for spec in argv[2:]:
        parts = spec.split("|")
        if len(parts) != 3 or not parts[2].strip():
            raise SystemExit(f"{spec!r}: expected GROUP|LABEL|ARGS")
        group, label, args = parts[0], parts[1], shlex.split(parts[2])
        walls = []
        for k in range(runs):
            walls.append(time_once(args))
            print(f"{label}: run {k + 1}: {walls[-1]:.1f} s", flush=True)
        rows.append([group, label, " ".join(args), runs, f"{median(walls):.1f}", f"{min(walls):.1f}",
                     f"{max(walls):.1f}", os.cpu_count()])
    with open(out + ".part", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["group", "label", "command", "runs", "median_s", "min_s", "max_s", "cores"])
        w.writerows(rows)
    os.replace(out + ".part", out)


if __name__ == "__main__":
    main(sys.argv[1:])
