#!/usr/bin/env python3
"""Times a 1500-s learn under each setting, one after the other on this machine
(build/bench/hexafly_bench_learn, RUNS runs of seed 1 each), into the CSV docs/RESULTS.md renders
("The cost of a step").

    scripts/bench_learn_csv.py OUT.csv RUNS "LABEL:NAME=VALUE NAME=VALUE" ...

Each argument after RUNS is a label, a colon and the settings (none: the default). Stop other
work first: the times are the machine's."""
import csv
import os
import re
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
BENCH = os.path.join(ROOT, "build", "bench", "hexafly_bench_learn")


def main(argv):
    if len(argv) < 3 or not argv[1].isdigit():
        raise SystemExit(__doc__)
    out, runs, rows = argv[0], argv[1], []
    for spec in argv[2:]:
        label, _, settings = spec.partition(":")
        res = subprocess.run([BENCH, runs, "0"] + settings.split(), capture_output=True, text=True)
        if res.returncode != 0:
            raise SystemExit(f"{BENCH}: {res.stderr.strip()}")
        walls = [float(m) for m in re.findall(r"run \d+: ([0-9.]+) s wall", res.stdout)]
        walls.sort()
        med = walls[len(walls) // 2] if len(walls) % 2 else 0.5 * (walls[len(walls) // 2 - 1] + walls[len(walls) // 2])
        rows.append([label, settings, len(walls), f"{med:.2f}", f"{walls[0]:.2f}", f"{walls[-1]:.2f}"])
        print(f"{label}: median {med:.2f} s over {len(walls)} runs", flush=True)
    with open(out + ".part", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["label", "settings", "runs", "median_s", "min_s", "max_s"])
        w.writerows(rows)
    os.replace(out + ".part", out)


if __name__ == "__main__":
    main(sys.argv[1:])
