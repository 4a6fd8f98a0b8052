#!/usr/bin/env python3
"""Joins studies of one experiment on the same seeds, each under its own settings, into one
CSV docs/RESULTS.md renders: a row per run, its first column `variant` the name given to the
study's folder, then the columns every study.csv has (seed, status, in_band, falls, ...).

    scripts/collect_variants.py OUT.csv NAME=STUDY_DIR[@COLUMN=VALUE] [...]

STUDY_DIR may also be a study.csv kept elsewhere (docs/results/...). @COLUMN=VALUE keeps only the rows of the study with that value (one condition of a study that
varied COLUMN). A study without study.csv (unfinished: hexafly --headless --resume DIR finishes it) is refused,
and so are studies whose seeds differ (the renderers pair runs by seed)."""
import csv
import os
import sys


def main(argv):
    if len(argv) < 2 or not all("=" in a for a in argv[1:]):
        raise SystemExit(__doc__)
    out, pairs = argv[0], [a.split("=", 1) for a in argv[1:]]
    studies, seeds = [], None
    for name, folder in pairs:
        folder, _, keep = folder.partition("@")
        path = folder if folder.endswith(".csv") else os.path.join(folder, "study.csv")
        if not os.path.exists(path):
            raise SystemExit(f"{folder}: no study.csv (an unfinished study: --resume it first)")
        rows = list(csv.DictReader(open(path)))
        if keep:
            column, _, value = keep.partition("=")
            if not rows or column not in rows[0]:
                raise SystemExit(f"{folder}: study.csv has no column {column}")
            rows = [r for r in rows if r[column] == value]
            if not rows:
                raise SystemExit(f"{folder}: no run with {column} = {value}")
        these = sorted(set(r["seed"] for r in rows))
        if seeds is not None and these != seeds:
            raise SystemExit(f"{folder}: its seeds differ from {pairs[0][1]}'s")
        seeds = these
        studies.append((name, rows))
    columns = [c for c in studies[0][1][0] if all(c in rows[0] for _, rows in studies)]
    tmp = out + ".part"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["variant"] + columns)
        for name, rows in studies:
            for r in rows:
                w.writerow([name] + [r[c] for c in columns])
    os.replace(tmp, out)
    print(f"{out}: {sum(len(r) for _, r in studies)} runs of {len(studies)} variants")


if __name__ == "__main__":
    main(sys.argv[1:])
