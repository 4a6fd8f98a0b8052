#!/usr/bin/env python3
"""Joins leave-one-out studies into the CSVs docs/RESULTS.md renders ("Departures that left the
default"): for each departure, the base study (hexafly's default, every departure in) and the
study that leaves it out (--set NAME=PAPER_VALUE), on the same seeds, as one table whose first
columns are NAME with the value each run had and with_departure (1: the default's run, 0: the
run without the departure).

    scripts/collect_loo.py DIR NAME=VALUE KIND[:FOLDER] [NAME=VALUE KIND[:FOLDER] ...]

DIR holds loo_KIND_base/ and loo_KIND_<NAME=VALUE with '=.,' as '_'>/ (KIND: learn or track;
KIND:FOLDER names the second loo_KIND_FOLDER/ instead, for a departure left out by an option
such as --phase-box). Where DIR also holds loo2_KIND_base/ and its loo2_KIND_... (20 more seeds
for a departure left undecided), their runs join the table. Writes
docs/results/models/loo_KIND_<name>.csv. The default's value of NAME comes from the base study's
runs (their summary.json settings)."""
import csv
import json
import os
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))


def folder_name(change):
    return change.translate(str.maketrans("=.,", "___"))


def default_value(study, name):
    runs = os.path.join(study, "runs")
    for d, _, files in os.walk(runs):
        if "summary.json" in files:
            v = json.load(open(os.path.join(d, "summary.json")))["settings"][name]
            return v if isinstance(v, str) else json.dumps(v)
    raise SystemExit(f"{study}: no run's summary.json to read {name} from")


def main(argv):
    if len(argv) < 3 or (len(argv) - 1) % 2:
        raise SystemExit(__doc__)
    src = argv[0]
    for change, kind in zip(argv[1::2], argv[2::2]):
        name, value = change.split("=", 1)
        kind, _, folder = kind.partition(":")
        folder = folder or folder_name(change)
        pairs = []
        for prefix in ("loo", "loo2"):
            base = os.path.join(src, f"{prefix}_{kind}_base")
            left = os.path.join(src, f"{prefix}_{kind}_{folder}")
            if prefix != "loo" and not os.path.exists(left):
                continue
            for d in (base, left):
                if not os.path.exists(os.path.join(d, "study.csv")):
                    raise SystemExit(f"{d}/study.csv: missing (the study has not finished)")
            pairs += [(base, default_value(base, name), 1), (left, value, 0)]
        rows, header = [], None
        for d, v, with_it in pairs:
            with open(os.path.join(d, "study.csv")) as f:
                r = csv.reader(f)
                h = next(r)
                cond = h.index("seed")  # the columns before seed name the study's factors (none here)
                h = h[cond:]
                if header and h != header:
                    raise SystemExit(f"{d}/study.csv: its columns differ from the base study's")
                header = h
                rows += [[v, with_it] + line[cond:] for line in r]
        out = os.path.join(ROOT, "docs", "results", "models", f"loo_{kind}_{name.split('.')[-1]}.csv")
        with open(out + ".part", "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow([name, "with_departure"] + header)
            w.writerows(rows)
        os.replace(out + ".part", out)
        print(f"{out}: {len(rows)} runs")


if __name__ == "__main__":
    main(sys.argv[1:])
