#!/usr/bin/env python3
"""Copies the landscapes of `study landscape` folders into docs/results/landscape/ for the
renderer (scripts/results_landscape.py): each condition's landscape_CONDITION.csv (mean and SD
over the seeds per point) as landscape_STUDY_CONDITION.csv, and one row per condition in
variants.csv with the settings the shape measures need (pad slip, stride, step period, the
robot's body length), taken from the condition's first run's summary.json.

    scripts/collect_landscapes.py STUDY_DIR [STUDY_DIR ...]
"""
import csv
import glob
import json
import os
import shutil
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "docs", "results", "landscape")
KEEP = ["physics.friction_slip", "controller.stride_mm", "controller.step_period_s", "physics.adhesion_nN"]


def conditions(study):
    for f in sorted(glob.glob(os.path.join(study, "landscape_*.csv"))):
        cond = os.path.basename(f)[len("landscape_"):-len(".csv")]
        runs = sorted(glob.glob(os.path.join(study, "runs", cond, "seed-*", "summary.json")))
        if not runs:
            sys.exit(f"{study}: no run of condition {cond} under runs/")
        yield cond, f, json.load(open(runs[0]))["settings"], len(runs)


def main(argv):
    if not argv:
        sys.exit(__doc__)
    os.makedirs(OUT, exist_ok=True)
    path = os.path.join(OUT, "variants.csv")
    rows = {}
    if os.path.exists(path):
        rows = {r["file"]: r for r in csv.DictReader(open(path))}
    for study in argv:
        name = os.path.basename(os.path.normpath(study))
        for cond, f, settings, seeds in conditions(study):
            target = f"landscape_{name}_{cond}.csv"
            shutil.copyfile(f, os.path.join(OUT, target))
            row = {"file": target, "study": name, "condition": cond, "seeds": seeds}
            row.update({k: settings[k] for k in KEEP})
            rows[target] = row
    with open(path + ".tmp", "w", newline="") as out:
        w = csv.DictWriter(out, ["file", "study", "condition", "seeds"] + KEEP)
        w.writeheader()
        for k in sorted(rows):
            w.writerow(rows[k])
    os.replace(path + ".tmp", path)


if __name__ == "__main__":
    main(sys.argv[1:])
