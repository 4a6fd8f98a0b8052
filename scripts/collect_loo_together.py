#!/usr/bin/env python3
"""Joins the test of the departures that did not pay one at a time, left out together, into
the CSV docs/RESULTS.md renders ("Left out together"): the same study with the default as it
is (WITH_DIR) and with those departures set to the paper's values (WITHOUT_DIR), on the same
held-out seeds, as one table whose first column `with_departures` says which (1: the default,
0: without them) and whose second lists the values they were left out with.

    scripts/collect_loo_together.py WITH_DIR WITHOUT_DIR KIND

KIND: learn or track. Writes docs/results/models/loo_together_KIND.csv. The values are read
from the runs' summary.json settings: every setting in which the two studies' runs differ.
Each row also gets its run's trial measures (scripts/collect_ladder_trials.py: the share of
learned trials whose reward fell, the median step over the last 60 trials, ...), from the
run's learn.csv (track: its track.csv, the frozen test)."""
import csv
import json
import os
import sys

from collect_ladder_trials import measures

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))


def settings(study):
    for d, _, files in sorted(os.walk(os.path.join(study, "runs"))):
        if "summary.json" in files:
            return json.load(open(os.path.join(d, "summary.json")))["settings"]
    raise SystemExit(f"{study}: no run's summary.json to read the settings from")


def text(v):
    return v if isinstance(v, str) else json.dumps(v)


def main(argv):
    if len(argv) != 3 or argv[2] not in ("learn", "track"):
        raise SystemExit(__doc__)
    with_dir, without_dir, kind = argv
    for d in (with_dir, without_dir):
        if not os.path.exists(os.path.join(d, "study.csv")):
            raise SystemExit(f"{d}/study.csv: missing (the study has not finished)")
    on, off = settings(with_dir), settings(without_dir)
    own = ("seed", "learning.map")  # (each run's own: its seed, the map it learned first in its folder)
    changed = sorted(k for k in off if k not in own and off.get(k) != on.get(k))
    if not changed:
        raise SystemExit(f"{without_dir}: its runs have the same settings as {with_dir}'s")
    values = "; ".join(f"{k}={text(off[k])}" for k in changed)
    rows, header, extra = [], None, None
    for d, flag in ((with_dir, 1), (without_dir, 0)):
        with open(os.path.join(d, "study.csv")) as f:
            r = csv.reader(f)
            h = next(r)
            cut = h.index("seed")
            if header and h[cut:] != header:
                raise SystemExit(f"{d}/study.csv: its columns differ from {with_dir}'s")
            header = h[cut:]
            for line in r:
                trials = os.path.join(d, "runs", "base", f"seed-{line[cut]}", f"{kind}.csv")
                m = measures(trials) if os.path.exists(trials) else {}
                extra = extra or list(m)
                rows.append([flag, values] + line[cut:] + [m.get(k, "") for k in extra])
    out = os.path.join(ROOT, "docs", "results", "models", f"loo_together_{kind}.csv")
    with open(out + ".part", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["with_departures", "left_out"] + header + (extra or []))
        w.writerows(rows)
    os.replace(out + ".part", out)
    print(f"{out}: {len(rows)} runs; left out: {values}")


if __name__ == "__main__":
    main(sys.argv[1:])
