#!/usr/bin/env python3
"""Joins the check of a default change into the CSV docs/RESULTS.md renders ("The default
against the former one"): the same study run with the current default and with the former
default's values set again (--set NAME=VALUE ...), on the same held-out seeds, as one table
whose first column `default` says which (current or former) and whose second lists the
former values.

    scripts/collect_default_change.py CURRENT_DIR FORMER_DIR KIND

KIND: learn or track. Writes docs/results/models/default_change_KIND.csv. The former values
are read from the runs' summary.json settings: every setting in which FORMER_DIR's runs
differ from CURRENT_DIR's."""
import csv
import json
import os
import sys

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
    current, former, kind = argv
    for d in (current, former):
        if not os.path.exists(os.path.join(d, "study.csv")):
            raise SystemExit(f"{d}/study.csv: missing (the study has not finished)")
    now, then = settings(current), settings(former)
    changed = sorted(k for k in then if k != "seed" and then.get(k) != now.get(k))
    if not changed:
        raise SystemExit(f"{former}: its runs have the same settings as {current}'s")
    values = "; ".join(f"{k}={text(then[k])}" for k in changed)
    rows, header = [], None
    for d, which in ((current, "current"), (former, "former")):
        with open(os.path.join(d, "study.csv")) as f:
            r = csv.reader(f)
            h = next(r)
            cut = h.index("seed")
            if header and h[cut:] != header:
                raise SystemExit(f"{d}/study.csv: its columns differ from {current}'s")
            header = h[cut:]
            rows += [[which, values] + line[cut:] for line in r]
    out = os.path.join(ROOT, "docs", "results", "models", f"default_change_{kind}.csv")
    with open(out + ".part", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["default", "former_values"] + header)
        w.writerows(rows)
    os.replace(out + ".part", out)
    print(f"{out}: {len(rows)} runs; former values: {values}")


if __name__ == "__main__":
    main(sys.argv[1:])
