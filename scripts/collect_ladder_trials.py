#!/usr/bin/env python3
"""Per-run measures of a ladder study's runs (or of a study varying one factor: its column
instead of `rung`), from each run's iterations CSV (learn.csv, or track.csv for a track
ladder's frozen tests; for the rungs' mechanisms in docs/RESULTS.md,
scripts/results_rungs.py): one row per run with

  learned_worse_share   of the trials the map learned from, the share whose reward fell (DRF < 0)
  step_last60_deg       the median length of the phase step over the last 60 iterations
  in_band_last60_share  the share of the last 60 windows within 0.05 BL/s of the reference
  box_edge_last60_share the share of the last 60 windows whose phases lie on an edge of the
                        paper's gait region [180, 270] x [0, 180] (docs/MODEL.md §2)

    scripts/collect_ladder_trials.py STUDY_DIR OUT.csv [ITERATIONS_CSV (learn.csv)]
"""
import csv
import glob
import math
import os
import statistics
import sys


def on_box_edge(p2, p3, tol=0.5):
    return any(abs(a - b) <= tol for a, b in ((p2, 180), (p2, 270), (p3, 0), (p3, 180), (p3, 360)))


def measures(path):
    rs = list(csv.DictReader(open(path)))
    learned = [r for r in rs if r["improved"] == "1"]
    last = rs[-60:]
    steps = [math.hypot(float(r["dphi2"]), float(r["dphi3"])) for r in last]
    return {
        "learned_worse_share": sum(float(r["drf"]) < 0 for r in learned) / len(learned) if learned else "",
        "step_last60_deg": statistics.median(steps) if steps else "",
        "in_band_last60_share": sum(abs(float(r["error"])) <= 0.05 for r in last) / len(last) if last else "",
        "box_edge_last60_share": sum(on_box_edge(float(r["phi2"]), float(r["phi3"])) for r in last) / len(last)
        if last else "",
    }


def main(argv):
    if len(argv) not in (2, 3):
        sys.exit(__doc__)
    study, out = argv[:2]
    name = argv[2] if len(argv) == 3 else "learn.csv"
    rows = []
    for f in sorted(glob.glob(os.path.join(study, "runs", "*", "seed-*", name))):
        run = os.path.dirname(f)
        factor, value = os.path.basename(os.path.dirname(run)).split("=", 1)
        if factor == "rung":  # "rung=3_learning.steps=error" -> rung 3
            value = value.split("_", 1)[0]
        row = {factor: value, "seed": os.path.basename(run).split("-", 1)[1]}
        row.update(measures(f))
        rows.append(row)
    factor = list(rows[0])[0]
    rows.sort(key=lambda r: (int(r[factor]) if factor == "rung" else r[factor], int(r["seed"])))
    with open(out + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    os.replace(out + ".tmp", out)


if __name__ == "__main__":
    main(sys.argv[1:])
